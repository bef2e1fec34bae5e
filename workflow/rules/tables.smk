# Tables (CSV + Markdown): runs, errors against the references, metric definitions, the paper's
# claims, error against cost (with its figure), the validation criteria against the experiments (with
# theirs; only when a scene with criteria runs), and the predicted cost of the full study.


rule tables:
    input:
        helpers=HELPER_CODE,
        collected=collected_files,
        experiments=all_experiment_files,
    output:
        runs_csv=report(f"{R}/tables/runs.csv", caption="../report/table.rst", category="Tables", labels={"table": "runs"}),
        runs_md=f"{R}/tables/runs.md",
        errors_csv=report(f"{R}/tables/errors.csv", caption="../report/table.rst", category="Tables", labels={"table": "errors"}),
        errors_md=f"{R}/tables/errors.md",
        metrics_csv=report(f"{R}/tables/metrics.csv", caption="../report/table.rst", category="Tables", labels={"table": "metrics"}),
        metrics_md=f"{R}/tables/metrics.md",
        cost_csv=report(f"{R}/tables/cost.csv", caption="../report/table.rst", category="Tables", labels={"table": "cost"}),
        cost_md=f"{R}/tables/cost.md",
        fig_png=report(f"{R}/figures/error_vs_walltime.png", caption="../report/error_vs_walltime.rst",
                       category="Figures", subcategory="Accuracy and cost", labels={"figure": "error_vs_walltime"}),
        fig_pdf=f"{R}/figures/error_vs_walltime.pdf",
    params:
        settings=SETTINGS,
        scenes=SCENES,
    log:
        f"{R}/tables/tables.log",
    script:
        "../scripts/tables.py"


rule validation:
    input:
        helpers=HELPER_CODE,
        collected=validated_collected_files,
        experiments=all_experiment_files,
    output:
        csv=report(f"{R}/tables/validation.csv", caption="../report/validation.rst", category="Tables",
                   labels={"table": "validation"}),
        md=f"{R}/tables/validation.md",
        png=report(f"{R}/figures/validation_vs_walltime.png", caption="../report/validation.rst",
                   category="Figures", subcategory="Accuracy and cost", labels={"figure": "validation_vs_walltime"}),
        pdf=f"{R}/figures/validation_vs_walltime.pdf",
    params:
        settings=SETTINGS,
        scenes=VALIDATED,
    log:
        f"{R}/tables/validation.log",
    script:
        "../scripts/validation_table.py"


rule claims:
    input:
        helpers=HELPER_CODE,
        collected=collected_files,
        experiments=all_experiment_files,
    output:
        csv=report(f"{R}/tables/claims.csv", caption="../report/claims.rst", category="Tables", labels={"table": "claims"}),
        md=f"{R}/tables/claims.md",
    params:
        settings=SETTINGS,
        scenes=SCENES,
    log:
        f"{R}/tables/claims.log",
    script:
        "../scripts/claims.py"


rule predict_cost:
    input:
        helpers=HELPER_CODE,
        collected=collected_files,
        study=config["cost"]["predict_for"],  # the study config it predicts
    output:
        csv=report(f"{R}/tables/cost_prediction.csv", caption="../report/cost_prediction.rst", category="Tables",
                   labels={"table": "cost_prediction"}),
        md=f"{R}/tables/cost_prediction.md",
    params:
        settings=SETTINGS,
    log:
        f"{R}/tables/cost_prediction.log",
    script:
        "../scripts/predict_cost.py"
