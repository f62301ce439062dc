rule: the agents run on the machine the machines file names
tests:
- glocal_multi_machine
edits:
- file: scripts/machines_launch.py
  anchor: |2
            lines.append("    <arg name=\"machine\" value=\"%s\"/>" % placed.get(agent, ""))
  replacement: |2
            lines.append("    <arg name=\"machine\" value=\"%s\"/>" % "")
