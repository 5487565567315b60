"""Results stored for the live copy (see :mod:`gearlib.precomputed`): empty in a source checkout; the
live copy's wheel carries one ``<key>.pickle`` per stored call, written when the book was built."""
