# Per scene, one dataset of all its runs along the scene's sweep dimensions.


rule collect:
    input:
        helpers=HELPER_CODE,
        runs=scene_run_files,
        benchmarks=scene_benchmark_files,
    output:
        f"{R}/collected/scene~{{scene}}.nc",
    log:
        f"{R}/collected/scene~{{scene}}.log",
    params:
        settings=SETTINGS,
        sweep=scene_sweep,
    script:
        "../scripts/collect.py"
