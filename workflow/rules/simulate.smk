# One solver run per row of the run table (study.run_table): netCDF, log and benchmark side by side.


rule simulate:
    output:
        nc=f"{R}/runs/{{run}}.nc",
    log:
        f"{R}/runs/{{run}}.log",
    benchmark:
        f"{R}/runs/{{run}}.benchmark.tsv"
    params:
        scene=run_scene,
        sweep=run_params,
        variant=None,
        solver=SOLVER,  # a changed solver reruns the run (params rerun trigger)
        scene_hash=run_scene_hash,  # so does a changed scene file, motion file or config entry
    threads: 1
    resources:
        runtime=estimated_runtime_minutes,
    script:
        "../scripts/simulate.py"
