"""``python -m hysteroguide.cli``."""

from . import main

main()
