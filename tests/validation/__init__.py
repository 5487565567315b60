"""Validation: gearlib against literature and independent references (ISO 6336, Tian's integrals by
quadrature, closed forms, hand-built receptances, independent time integration). Each test names its
source and its tolerance; the unit tests beside ``tests/validation`` check the code's own laws."""
