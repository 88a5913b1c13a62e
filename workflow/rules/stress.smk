# Stage 3: the rest states of the pulse series -> the per-grain pressure statistics (Fig. 7), the
# fluidized series' pressure maps (Fig. 6(b)), force chains and structural AUCs (Sec. IV.A), and
# C(n_p), dPi against the definition of Pi and the coarse-graining width (fig_resolution, the
# intermittent series). The series cases of the jammed,
# intermittent and fluidized regimes are named in config["stress"]["regimes"]; Fig. 6 shows the
# fluidized one.


rule make_stress_maps:
    """x-averaged pressure maps of every rest state of one series (Fig. 6(b))."""
    input:
        rest="results/pulses/series/{case}/seed{seed}_rest.nc",
        summary="results/pulses/series/{case}/seed{seed}_summary.nc",
    output:
        "results/stress/maps/{case}/seed{seed}.nc",
    log:
        "results/logs/make_stress_maps/{case}_seed{seed}.log",
    benchmark:
        "results/benchmarks/make_stress_maps/{case}_seed{seed}.tsv"
    threads: 1
    resources:
        mem_mb=series_analysis_job()["mem_mb"],
        runtime=series_analysis_job()["runtime"],
    params:
        stage="stress-maps",
        settings=stage_settings("stress-maps"),
        code=stage_code("stress-maps"),
    script:
        "../scripts/stage.py"


rule make_resolution:
    """C(n_p) and dPi of one series per grain, of the 3-D field and of the x-averaged maps against the width."""
    input:
        rest="results/pulses/series/{case}/seed{seed}_rest.nc",
        summary="results/pulses/series/{case}/seed{seed}_summary.nc",
    output:
        "results/stress/resolution/{case}/seed{seed}.nc",
    log:
        "results/logs/make_resolution/{case}_seed{seed}.log",
    benchmark:
        "results/benchmarks/make_resolution/{case}_seed{seed}.tsv"
    threads: 1
    resources:
        mem_mb=resolution_job()["mem_mb"],
        runtime=resolution_job()["runtime"],
    params:
        stage="resolution",
        settings=stage_settings("resolution"),
        code=stage_code("resolution"),
    script:
        "../scripts/stage.py"


rule make_pressure_statistics:
    """PDFs of the per-grain pressure Pi, correlations C(n_p) and increments dPi of the three regimes (Fig. 7)."""
    input:
        **regime_series(),
    output:
        "results/statistics/pressure_statistics.nc",
    log:
        "results/logs/make_pressure_statistics/pressure_statistics.log",
    benchmark:
        "results/benchmarks/make_pressure_statistics/pressure_statistics.tsv"
    threads: 1
    resources:
        mem_mb=series_analysis_job(3)["mem_mb"],
        runtime=series_analysis_job(3)["runtime"],
    params:
        stage="pressure-statistics",
        settings=stage_settings("pressure-statistics"),
        code=stage_code("pressure-statistics"),
    script:
        "../scripts/stage.py"


rule make_structure_auc:
    """How well rest-state observables of the focal region predict the next pulse's outcome (Sec. IV.A)."""
    input:
        rest=series_file("intermittent", "rest"),
        summary=series_file("intermittent", "summary"),
    output:
        "results/statistics/structure.nc",
    log:
        "results/logs/make_structure_auc/structure.log",
    benchmark:
        "results/benchmarks/make_structure_auc/structure.tsv"
    threads: 1
    resources:
        mem_mb=series_analysis_job()["mem_mb"],
        runtime=series_analysis_job()["runtime"],
    params:
        stage="structure-auc",
        settings=stage_settings("structure-auc"),
        code=stage_code("structure-auc"),
    script:
        "../scripts/stage.py"


rule make_force_chains:
    """Force chains of the fluidized series' last rest state across x = 0 (Fig. 6(a))."""
    input:
        last=series_file("fluidized", "last"),
    output:
        "results/stress/chains.nc",
    log:
        "results/logs/make_force_chains/chains.log",
    benchmark:
        "results/benchmarks/make_force_chains/chains.tsv"
    threads: 1
    resources:
        mem_mb=LIGHT_JOB["mem_mb"],
        runtime=LIGHT_JOB["runtime"],
    params:
        stage="force-chains",
        settings=stage_settings("force-chains"),
        code=stage_code("force-chains"),
    script:
        "../scripts/stage.py"


rule make_mean_map:
    """The fluidized series' mean pressure map and its principal-direction field (Fig. 6(b))."""
    input:
        maps=regime_maps("fluidized"),
    output:
        "results/stress/mean_map.nc",
    log:
        "results/logs/make_mean_map/mean_map.log",
    benchmark:
        "results/benchmarks/make_mean_map/mean_map.tsv"
    threads: 1
    resources:
        mem_mb=LIGHT_JOB["mem_mb"],
        runtime=LIGHT_JOB["runtime"],
    params:
        stage="mean-map",
        settings=stage_settings("mean-map"),
        code=stage_code("mean-map"),
    script:
        "../scripts/stage.py"
