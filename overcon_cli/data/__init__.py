"""Reading data: the validated catalog of the paper's tables and the users' parameter files."""
