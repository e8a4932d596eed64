add_subdirectory(icosa)
