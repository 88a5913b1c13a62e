# Stage 2: the three pulse protocols of Sec. III: single pulses and series on the packing of seed
# pulses.seed, the sweep on each packing of sweep.seeds.
# Series and sweep keep a resumable checkpoint after every pulse in results/checkpoints/ (outside
# the declared outputs, which Snakemake deletes before a job runs), removed once the outputs exist.


rule run_single_pulse:
    """One time-resolved pulse of amplitude single.cases[case]: V_f(t) and the focal-plane field (Fig. 3)."""
    input:
        packing=packing_file,
    output:
        "results/pulses/single/{case}/seed{seed}.nc",
    log:
        "results/logs/run_single_pulse/{case}_seed{seed}.log",
    benchmark:
        "results/benchmarks/run_single_pulse/{case}_seed{seed}.tsv"
    priority: PRIORITY["single"]
    threads: config["execution"]["dem_threads"]
    resources:
        mem_mb=dem_job("single")["mem_mb"],
        runtime=dem_job("single")["runtime"],
    params:
        stage="single-pulse",
        settings=stage_settings("single-pulse"),
        code=stage_code("single-pulse"),
    script:
        "../scripts/stage.py"


rule run_pulse_series:
    """series.n_pulses pulses at series.cases[case]: per-pulse outcomes and every rest state (Fig. 4, 6, 7)."""
    input:
        packing=packing_file,
    output:
        summary="results/pulses/series/{case}/seed{seed}_summary.nc",
        rest="results/pulses/series/{case}/seed{seed}_rest.nc",
        last="results/pulses/series/{case}/seed{seed}_last.nc",
    log:
        "results/logs/run_pulse_series/{case}_seed{seed}.log",
    benchmark:
        "results/benchmarks/run_pulse_series/{case}_seed{seed}.tsv"
    priority: PRIORITY["series"]
    threads: config["execution"]["dem_threads"]
    resources:
        mem_mb=dem_job("series")["mem_mb"],
        runtime=dem_job("series")["runtime"],
    params:
        stage="pulse-series",
        settings=stage_settings("pulse-series"),
        code=stage_code("pulse-series"),
    script:
        "../scripts/stage.py"


rule run_amplitude_sweep:
    """The amplitude sweep up then down, sweep.cycles times, on the packing of one seed (Fig. 5)."""
    input:
        packing=packing_file,
    output:
        summary="results/pulses/sweep/seed{seed}_summary.nc",
        rest="results/pulses/sweep/seed{seed}_rest.nc",
        last="results/pulses/sweep/seed{seed}_last.nc",
    log:
        "results/logs/run_amplitude_sweep/seed{seed}.log",
    benchmark:
        "results/benchmarks/run_amplitude_sweep/seed{seed}.tsv"
    priority: PRIORITY["sweep"]
    threads: config["execution"]["dem_threads"]
    resources:
        mem_mb=dem_job("sweep")["mem_mb"],
        runtime=dem_job("sweep")["runtime"],
    params:
        stage="sweep",
        settings=stage_settings("sweep"),
        code=stage_code("sweep"),
    script:
        "../scripts/stage.py"
