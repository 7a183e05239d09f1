"""Catalog data of the paper (YAML), shipped as overcon_cli.catalog_data."""
