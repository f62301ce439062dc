# Overlay for test/first_replies.test: the paper's literal reply rule (stop at the first check
# that finds a reply).
agent: {reply_policy: first}
