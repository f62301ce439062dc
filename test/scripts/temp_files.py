"""A unittest case with a temporary folder for the input files it writes (removed after each test)."""
import os
import tempfile
import unittest


class TempFilesCase(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, text):
        """Writes `text` to `name` in the test's folder; returns the path."""
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path
