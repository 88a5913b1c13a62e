rule make_packing:
    output:
        "results/packing/seed{seed}.nc",
    log:
        "results/logs/make_packing/seed{seed}.log",
    benchmark:
        "results/benchmarks/make_packing/seed{seed}.tsv"
    threads: 2
    resources:
        mem_mb=1000,
        runtime=60,
    params:
        dem=section_json("dem"),
        packing=section_json("packing"),
        code=code("dem", "io.py", "stages.py"),
    script:
        "../scripts/make_packing.py"
