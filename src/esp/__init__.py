"""esp: evolved virtual creatures that learn skill after skill with the ESP method."""

__version__ = "0.1.0"
