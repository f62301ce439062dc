# Sphinx configuration of the GLocal manual (scripts/build_docs.sh; Debian's python3-sphinx and
# python3-myst-parser). The pages stay Markdown; warnings are errors in the build (-W), so a
# broken link between pages or to a heading fails it.
project = "GLocal"
author = "GLocal developers"
extensions = ["myst_parser"]
source_suffix = {".md": "markdown"}
master_doc = "index"
exclude_patterns = ["_build"]
# Links to headings ([text](page.md#heading-anchor)) resolve for headings down to level 3.
myst_heading_anchors = 3
html_theme = "alabaster"
html_static_path = []
