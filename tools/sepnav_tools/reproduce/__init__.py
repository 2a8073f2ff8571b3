"""Reproduction report of the paper (issue 6): `make reproduce` / `python -m sepnav_tools.reproduce`.

Runs sepnav (dispersion, table1, campaign with the cone and SIL estimators) into cached folders under
build/reproduce/, then writes docs/reproduction.md and docs/figures/*.png (docs/reproduction.md, "Run")."""
