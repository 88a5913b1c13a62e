from grains import stages

stages.plot_rule(snakemake)   # logs to the rule's log itself; a user-caused failure ends it with one line
