# The viz node (glocal_viz), loaded into viz/ of the run namespace (launch arg rviz:=true or viz:=true).

# At most this many MarkerArray messages per wall second on `markers`, > 0 [Hz]; a frame goes out
# only when something changed. Wall time, so a bag replayed at any rate is drawn alike. Default: 10.
publish_rate_hz: 10.0
# Frame of every marker (RViz's fixed frame in config/glocal.rviz), not empty. Default: map.
frame_id: map
