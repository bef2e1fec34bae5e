# Figures (PNG + PDF) from the collected datasets and the run files; an animation on request.

report: "../report/workflow.rst"


rule figure_series:
    input:
        helpers=HELPER_CODE,
        collected=figure_collected_files,
        experiments=all_experiment_files,
    output:
        png=report(f"{R}/figures/{{figure}}.png", caption="../report/figure.rst", category="Figures",
                   subcategory="Time histories", labels={"figure": "{figure}"}),
        pdf=f"{R}/figures/{{figure}}.pdf",
    params:
        settings=SETTINGS,
        spec=figure_spec,
    wildcard_constraints:
        figure="|".join(SERIES_FIGURES) or "(?!)",
    script:
        "../scripts/plot_series.py"


rule figure_snapshots:
    input:
        helpers=HELPER_CODE,
        runs=snapshot_run_files,
    output:
        png=report(f"{R}/figures/{{figure}}.png", caption="../report/figure.rst", category="Figures",
                   subcategory="Snapshots", labels={"figure": "{figure}"}),
        pdf=f"{R}/figures/{{figure}}.pdf",
    params:
        settings=SETTINGS,
        spec=figure_spec,
    wildcard_constraints:
        figure="|".join(SNAPSHOT_FIGURES) or "(?!)",
    script:
        "../scripts/plot_snapshots.py"


rule animate:
    input:
        helpers=HELPER_CODE,
        nc=f"{R}/runs/{{run}}.nc",
    output:
        gif=report(f"{R}/animations/{{run}}.gif", caption="../report/animation.rst", category="Animations",
                   labels={"run": "{run}"}),
    params:
        settings=SETTINGS,
        fps=2,
    script:
        "../scripts/animate.py"
