# The default run's result kept in the repository (grains.publish): the main figures as PNG and the
# small datasets they are drawn from, copied into config["publish"]["folder"] with provenance.nc (the
# code hash of every stage and figure, the config, the package versions, each file's sha256). Only
# where the config has a publish section (config/config.yaml); tests/test_published.py checks it.
PUBLISHED = published_sources()


rule publish_results:
    """Copy the figures and their small datasets into the tracked folder, with their provenance."""
    input:
        files=PUBLISHED,
    output:
        [f"{config['publish']['folder']}/provenance.nc"] + [published_copy(f) for f in PUBLISHED],
    log:
        "results/logs/publish_results/publish.log",
    benchmark:
        "results/benchmarks/publish_results/publish.tsv"
    threads: 1
    resources:
        mem_mb=LIGHT_JOB["mem_mb"],
        runtime=LIGHT_JOB["runtime"],
    params:
        stage="publish",
        settings=stage_settings("publish"),
        code=stage_code("publish"),
    script:
        "../scripts/stage.py"
