# The ablation of snapshot replies (results/size_study/README.md).
agent: {reply_state: live}
