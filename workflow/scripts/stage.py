from grains import stages

stages.run_rule(snakemake)   # logs to the rule's log itself; a user-caused failure ends it with one line
