#pragma once
// Not compiled: the layering check must reject this include of a higher layer (CMakeLists.txt,
// test layering_catches_an_upward_include).
#include "tessera/io/snapshot.hpp"
