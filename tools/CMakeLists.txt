# Thin command-line programs over the libraries; one subdirectory per program.
wsdf_add_subdirectories()
