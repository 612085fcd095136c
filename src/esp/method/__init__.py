"""The ESP method (paper section 3): syllabus, encapsulation, pandemonium, stage runner."""
