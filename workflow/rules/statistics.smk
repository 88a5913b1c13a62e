# Stage 4: statistics over pulses (phi against amplitude; the stress statistics of issue 4 join here).


rule make_phi:
    input:
        series_summaries(),
    output:
        "results/statistics/phi.nc",
    log:
        "results/logs/make_phi/phi.log",
    benchmark:
        "results/benchmarks/make_phi/phi.tsv"
    threads: 1
    resources:
        mem_mb=LIGHT_JOB["mem_mb"],
        runtime=LIGHT_JOB["runtime"],
    params:
        code=code("analysis/fluidized.py", "model/two_state.py", "io.py"),
    script:
        "../scripts/make_phi.py"
