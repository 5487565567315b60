"""Book machinery: the chapters' stored outputs, the views for the live site, the strict build's pages
in a browser (layout, live kernels), the student edition."""
