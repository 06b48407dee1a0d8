wsdf_add_subdirectories()
