// A ui/ source that includes a GL header: tests/CMakeLists.txt checks that cmake/CheckLayers.cmake
// refuses it (the test tree stands in for the source folder).
#include <epoxy/gl.h>
