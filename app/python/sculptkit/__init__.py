"""Sculpt processing for character rigging (Pixar's Sculpt Transfer, Bandage and Relax).

The compiled extension `sculptkit._core` holds the API; this package re-exports it, so
`import sculptkit` is all a script needs. Pure-Python front ends live beside it as submodules.
"""
from ._core import *  # noqa: F401,F403 (the extension's public API is the package's)
from ._core import __doc__  # noqa: F401
