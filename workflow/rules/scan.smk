# The threshold scan (grains.analysis.scan): short chains of pulses from each packing at rest on a coarse
# bracket of amplitudes, a checkpoint that picks the fine pass's amplitudes inside it, then phi(P_DEM)
# and P_1/2 pooled over both passes. Off unless the config has a scan section; the scene's series and
# single pulses name their amplitudes in the config, chosen from this scan's result (README).


rule run_scan_chain:
    """scan.<pass>.n_pulses pulses at one amplitude of the threshold scan, from the packing at rest."""
    input:
        packing=packing_file,
    output:
        chain="results/scan/{scan_pass}/P{amplitude}/seed{seed}.nc",
    log:
        "results/logs/run_scan_chain/{scan_pass}_P{amplitude}_seed{seed}.log",
    benchmark:
        "results/benchmarks/run_scan_chain/{scan_pass}_P{amplitude}_seed{seed}.tsv"
    wildcard_constraints:
        scan_pass="bracket|refine",
        amplitude=r"\d+(\.\d+)?",
    priority: PRIORITY["scan"]
    threads: config["execution"]["dem_threads"]
    resources:
        mem_mb=scan_job("mem_mb"),
        runtime=scan_job("runtime"),
    params:
        stage="scan-chain",
        settings=stage_settings("scan-chain"),
        code=stage_code("scan-chain"),
    script:
        "../scripts/stage.py"


checkpoint scan_bracket:
    """The coarse pass pooled over packings, and the amplitudes of the fine pass inside its bracket."""
    input:
        chains=bracket_chains(),
    output:
        "results/scan/bracket.nc",
    log:
        "results/logs/scan_bracket/bracket.log",
    benchmark:
        "results/benchmarks/scan_bracket/bracket.tsv"
    threads: 1
    resources:
        mem_mb=LIGHT_JOB["mem_mb"],
        runtime=LIGHT_JOB["runtime"],
    params:
        stage="scan-bracket",
        settings=stage_settings("scan-bracket"),
        code=stage_code("scan-bracket"),
    script:
        "../scripts/stage.py"


rule make_scan_threshold:
    """phi(P_DEM) with Wilson intervals and P_1/2 with its profile interval, both passes pooled."""
    input:
        chains=all_scan_chains,
    output:
        "results/scan/threshold.nc",
    log:
        "results/logs/make_scan_threshold/threshold.log",
    benchmark:
        "results/benchmarks/make_scan_threshold/threshold.tsv"
    threads: 1
    resources:
        mem_mb=LIGHT_JOB["mem_mb"],
        runtime=LIGHT_JOB["runtime"],
    params:
        stage="scan-threshold",
        settings=stage_settings("scan-threshold"),
        code=stage_code("scan-threshold"),
    script:
        "../scripts/stage.py"
