rule: clock/max_rate_hz caps the tick rate
tests:
- clock_rate
edits:
- file: src/glocal_clock/src/clock_node.cpp
  anchor: |2
      if (params_.max_rate_hz <= 0) {
  replacement: |2
      if (true) {
