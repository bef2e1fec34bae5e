# The stability study: one run per variant of config stability.run_variants (a base scene + solver
# overrides, see workflow/scripts/study.py; a variant that repeats a study run exactly reads that run's
# file instead, see study.link_shared_variants), a table of status, errors, energy and first warning sign,
# and a figure of time reached and histories.


rule simulate_stability:
    output:
        nc=f"{R}/stability/{{variant}}.nc",
    log:
        f"{R}/stability/{{variant}}.log",
    benchmark:
        f"{R}/stability/{{variant}}.benchmark.tsv"
    params:
        scene=variant_scene,
        sweep={},
        variant="{variant}",
        solver=SOLVER,
        scene_hash=variant_scene_hash,
    threads: 1
    resources:
        runtime=variant_runtime_minutes,
    script:
        "../scripts/simulate.py"


rule stability_table:
    input:
        helpers=HELPER_CODE,
        runs=stability_run_files,
        benchmarks=stability_benchmark_files,
    output:
        csv=report(f"{R}/tables/stability.csv", caption="../report/stability_table.rst", category="Stability",
                   labels={"table": "stability"}),
        md=f"{R}/tables/stability.md",
    params:
        settings=SETTINGS,
        variants=VARIANTS,
        shared=STABILITY["same_as"].dropna().rename(lambda run: run.split("/", 1)[1]).to_dict(),
    log:
        f"{R}/tables/stability.log",
    script:
        "../scripts/stability_table.py"


rule stability_figure:
    input:
        helpers=HELPER_CODE,
        runs=stability_run_files,
        table=f"{R}/tables/stability.csv",
    output:
        png=report(f"{R}/figures/stability.png", caption="../report/stability_figure.rst", category="Stability",
                   labels={"figure": "stability"}),
        pdf=f"{R}/figures/stability.pdf",
    params:
        settings=SETTINGS,
        variants=VARIANTS,
    log:
        f"{R}/figures/stability.log",
    script:
        "../scripts/plot_stability.py"
