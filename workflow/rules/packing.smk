# Stage 1: one packing per seed of packing.seeds, rained and settled (Sec. II.D).


rule make_packing:
    """Rain and settle the packing of one seed: a restartable state at rest (Sec. II.D)."""
    output:
        "results/packing/seed{seed}.nc",
    log:
        "results/logs/make_packing/seed{seed}.log",
    benchmark:
        "results/benchmarks/make_packing/seed{seed}.tsv"
    # first: a rule's priority does not reach the jobs upstream of it, so the packings the longest chains
    # start from are rained before any chain takes a core
    priority: PRIORITY["packing"]
    threads: config["execution"]["dem_threads"]
    resources:
        mem_mb=dem_job("packing")["mem_mb"],
        runtime=dem_job("packing")["runtime"],
    params:
        stage="packing",
        settings=stage_settings("packing"),
        code=stage_code("packing"),
    script:
        "../scripts/stage.py"
