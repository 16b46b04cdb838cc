"""Placeholder: filled by the FML bindings."""
