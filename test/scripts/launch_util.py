"""The tests use the tools' launcher (scripts/launch_util.py): one implementation."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from launch_util import free_port, roslaunch  # noqa: E402,F401
