# The ablation of cheapest insertion (results/size_study/README.md).
agent: {won_task_insertion: append}
