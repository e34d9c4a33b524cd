"""Sphinx configuration of the morphosym web book (copied into build/html-src by `morphosym build --html`)."""

project = "morphosym"
author = "the morphosym team"
copyright = "the morphosym team"
# MathJax served from the book itself (no CDN: the book reads offline, and CI has no internet)
extensions = [
    "myst_nb",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinx-mathjax-offline",
]
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
napoleon_numpy_docstring = True
napoleon_google_docstring = False
autodoc_typehints = "description"
nb_execution_mode = "cache"
# the cache of executed notebooks: set by morphosym build --html beside the book, keyed by the source
nb_execution_cache_path = "html-cache"
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_merge_streams = True
# a Markdown output (a record shown by teaching.show) is parsed as MyST, so that its $$ blocks and amsmath
# environments are mathematics, as on the chapter pages (the default, CommonMark, leaves them raw TeX)
nb_render_markdown_format = "myst"
# no widget JavaScript from a CDN: the static book shows each slider's static twin beside it
nb_ipywidgets_js = {}
html_theme = "furo"
html_title = "morphosym: morphoelasticity, derived and checked"
html_last_updated_fmt = None
html_show_sphinx = False
html_copy_source = False
exclude_patterns = ["_build"]
suppress_warnings = ["mystnb.unknown_mime_type"]
