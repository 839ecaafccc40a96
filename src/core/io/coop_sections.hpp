// Readers of the cooperative sections [object] and [object_path]
// (coop_read_object.cpp), in the style of core/io/sections.hpp.
#pragma once

#include "core/spec/transport_spec.hpp"
#include "core/io/toml_reader.hpp"

namespace mm::coop_io {

void read_object(const scenario_io::TableReader& root, ObjectSpec& out);
// Poses and speed; heading_scale and prepare() are the loader's, once the
// grasp points are known.
void read_object_path(const scenario_io::TableReader& root, PosePath& out);

}  // namespace mm::coop_io
