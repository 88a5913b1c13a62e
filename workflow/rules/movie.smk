# Movie 3 of the paper (its supplementary movies): `snakemake --cores 1 movie`; part of the default run
# where the config publishes (its frame at switch-off is a committed picture, publish.smk). One pulse at
# the amplitude of single.cases[movie.case] from the packing of pulses.seed, the grains of the slab
# |x| < movie.half_width frame by frame, rendered as MP4 with a still at switch-off (docs/workflow.md).


rule run_movie_pulse:
    """One pulse at single.cases[movie.case]: the slab around the focal plane every movie.stride frames."""
    input:
        packing=packing_file,
    output:
        "results/movies/data/slab_seed{seed}.nc",
    log:
        "results/logs/run_movie_pulse/seed{seed}.log",
    benchmark:
        "results/benchmarks/run_movie_pulse/seed{seed}.tsv"
    priority: PRIORITY["single"]
    threads: config["execution"]["dem_threads"]
    resources:
        mem_mb=dem_job("single")["mem_mb"],
        runtime=dem_job("single")["runtime"],
    params:
        stage="movie-pulse",
        settings=stage_settings("movie-pulse"),
        code=stage_code("movie-pulse"),
    script:
        "../scripts/stage.py"


rule make_movie:
    """Movie 3 as MP4 (H.264) and its frame at switch-off as PNG."""
    input:
        slab=f"results/movies/data/slab_seed{seed()}.nc",
    output:
        movie="results/movies/movie3.mp4",
        frame="results/figures/movie3_frame.png",
    log:
        "results/logs/make_movie/movie3.log",
    benchmark:
        "results/benchmarks/make_movie/movie3.tsv"
    threads: 1
    resources:
        mem_mb=LIGHT_JOB["mem_mb"],
        runtime=movie_job("runtime"),
    params:
        stage="movie",
        settings=stage_settings("movie"),
        code=stage_code("movie"),
    script:
        "../scripts/stage.py"


rule movie:
    """Movie 3 and its still (on demand: snakemake --cores 1 movie)."""
    input:
        "results/movies/movie3.mp4",
        "results/figures/movie3_frame.png",
