"""Behaviour-tree leaves and decorators that call the skills library."""
