// mj_loadXML, one call at a time across threads (src/mujoco only: model.cpp and model_file.cpp).
#pragma once

#include <mujoco/mujoco.h>

namespace armkin::mj {

// MuJoCo's XML loader keeps a process-wide "last model" (for mj_saveLastXML); the lesson loads
// its seeds' models on the thread pool, so the loads are serialised here. Null on failure, with
// MuJoCo's message in error.
mjModel* load_xml(const char* path, char* error, int error_size);

}  // namespace armkin::mj
