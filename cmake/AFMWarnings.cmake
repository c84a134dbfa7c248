# The project's own warning flags; every target of ours builds clean with them.
set(AFM_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual)
# VTK's macros end with a statement of their own, so `vtkTypeMacro(...);` trips -Wpedantic's
# extra-semicolon check; VTK modules use the same flags without it.
set(AFM_VTK_WARNING_FLAGS ${AFM_WARNING_FLAGS})
list(REMOVE_ITEM AFM_VTK_WARNING_FLAGS -Wpedantic)
