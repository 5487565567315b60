"""The index of the results stored for the live copy (see :mod:`gearlib.stored_results`): empty in a
source checkout; the live copy's wheel carries ``index.json`` (the site folder that serves one
``<key>.pickle`` per stored call, written when the book was built, and the keys)."""
