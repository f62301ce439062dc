rule: under message loss the environment sends the latest world state again
tests:
- glocal_fault_message_loss_5_percent_glocal
edits:
- file: src/glocal_ros/include/glocal_ros/repeating_publisher.h
  anchor: |2
          if (last_ && again()) pub_.publish(*last_);
  replacement: |2
          if (false && last_ && again()) pub_.publish(*last_);
