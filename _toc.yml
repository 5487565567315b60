# Table of contents (Jupyter Book 1.x, sphinx-external-toc).  Chapters are numbered.
format: jb-book
root: book/preface
options:
  numbered: true
chapters:
  - file: book/gear_pair
  - file: book/mesh_stiffness
  - file: book/friction
  - file: book/equations
  - file: book/linear_modes
  - file: book/time_response
  - file: book/spectra
  - file: book/beyond
  - file: book/cracked_tooth
  - file: book/crack_detection
  - file: book/stiffness_models
  - file: book/your_gear_pair
  - file: book/scorecard
  - file: book/gaps
  - file: book/forensics
  - file: book/bibliography
