"""Fuzz tests (issue 10): hostile inputs, file kinds and catalog mutations never cost a batch."""
