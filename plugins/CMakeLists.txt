# One folder per stage family, in pipeline order.
add_subdirectory(sources)
add_subdirectory(unfolders)
add_subdirectory(gridders)
add_subdirectory(matchers)
add_subdirectory(mappers)
add_subdirectory(smoothers)
add_subdirectory(assemblers)
add_subdirectory(analyzers)
