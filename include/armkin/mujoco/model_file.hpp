// Model files as users have them: MJCF or URDF (told apart by the root element, not the file
// name, in the model-I/O layer: armkin/model_io.hpp), with mesh files that may be missing and
// attributes from a newer MuJoCo. The one loader behind every command's --model: its pre-edit
// step checks and edits the layer's document before MuJoCo's own parser sees the file. Does not
// include <mujoco/mujoco.h>.
//
// For kinematics, what cannot change a frame may be dropped before MuJoCo compiles the file:
// geoms whose mesh or height-field file is missing (with those assets and the contact pairs that
// name them), textures and skins whose files are missing, and MuJoCo 3 attributes that MuJoCo 2.2
// rejects and only physics or rendering reads. A URDF keeps its fixed links as bodies (MuJoCo
// fuses them by default). For physics only textures and skins with missing files are dropped
// (they only colour a picture); a model with missing mesh or height-field files is refused.
#pragma once

#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/model_io.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/version.hpp"

namespace armkin::mj {

// The layer's (model_io.hpp).
using armkin::ModelFormat;
using armkin::format_name;

// What the model is loaded for.
enum class ModelUse {
  kKinematics,  // frames only: missing asset files and physics-only MuJoCo 3 attributes are dropped
  kPhysics,     // collision geometry and dynamics: missing meshes and height fields are an error
};

struct ModelFileOptions {
  ModelUse use = ModelUse::kKinematics;
  // The MuJoCo that will compile the result, as mj_version() numbers it (version.hpp); 0: the
  // linked MuJoCo. MuJoCo 3 attributes are only dropped below 3.0.
  int mujoco_version = 0;
};

// What was changed in the file before compiling, and the one-line notes that say so.
struct ModelFileEdits {
  int mesh_geoms_dropped = 0;   // MJCF geoms, or URDF <visual>/<collision> elements, whose mesh is missing
  int mesh_assets_dropped = 0;  // MJCF <mesh> assets, or distinct URDF mesh files, that are missing
  int contact_pairs_dropped = 0;           // MJCF <pair> elements that named a dropped geom
  std::vector<std::string> missing_files;  // the mesh files looked for, resolved, in file order
  // MJCF assets other than meshes whose files are missing: textures and skins (for any use: they
  // only colour a picture), height fields and their geoms (for kinematics; physics refuses them).
  int textures_dropped = 0, skins_dropped = 0, hfields_dropped = 0, hfield_geoms_dropped = 0;
  int materials_edited = 0;  // materials that named a dropped texture (it is unset, the colour stays)
  std::vector<std::string> missing_asset_files;  // their files, resolved, in file order
  std::vector<std::string> attributes_dropped;  // e.g. "kv on position (7)", in file order
  bool fixed_links_kept = false;  // URDF: compiled with fusestatic="false"
  // One line each, for the user: what was dropped and why. Empty when nothing was.
  std::vector<std::string> notes;
};

// A model file read and edited, not compiled yet.
struct PreparedModel {
  std::string path;  // the file as given
  ModelFormat format = ModelFormat::kMjcf;
  ModelFileEdits edits;
  // The text MuJoCo compiles, every file reference in it absolute (includes inlined). Empty: the
  // file compiles as it is, from its own path.
  std::string xml;
  // URDF: per element of xml, in document order, its line in the user's file (0: added by
  // armkin), so that MuJoCo's "line N" of the edited text names the user's line.
  std::vector<int> source_lines;
};

// Checks and edits a model file's document for options.use (in place: once per ModelFile; the
// edits place no frame, so the MJCF text reader may read the same document afterwards). Throws
// InputError when the file has a URDF joint whose type is not revolute, continuous, prismatic,
// fixed or planar (MuJoCo 2.2.2 crashes on an unknown one, and cannot place a floating one below
// the root), or (for physics) names mesh files that are missing. Every command's model, and
// Python's, is read here first.
// Also refused there: a URDF revolute or prismatic joint without <limit>, with a <limit> that
// has no lower or no upper, or whose lower is not below its upper; a URDF <mimic>.
PreparedModel prepare_model_file(ModelFile& file, const ModelFileOptions& options = {});
// read_model_file(path) (model_io.hpp: a missing file, not XML, neither MJCF nor URDF, a number
// that is not finite in the file or an included one, a bad <include>, a model over the layer's
// size bounds, such as kMaxModelBodies, or a range that would vanish), then the above.
PreparedModel prepare_model_file(const std::string& path, const ModelFileOptions& options = {});
using armkin::kMaxModelBodies;  // the layer's (model_io.hpp)

// A compiled model and what was done to its file.
struct LoadedModel {
  std::string path;
  ModelFormat format = ModelFormat::kMjcf;
  ModelFileEdits edits;
  std::vector<std::string> notes;  // = edits.notes: one line each, to print on stderr
  ModelPtr model;
};

// prepare_model_file, then MuJoCo's compiler (the edited text goes through a temporary file in
// a fresh directory of its own, removed afterwards). Throws InputError as prepare_model_file
// does, or with MuJoCo's message when it rejects the model.
LoadedModel load_model_file(const std::string& path, const ModelFileOptions& options = {});
// The same for a file already read (its document is edited in place).
LoadedModel load_model_file(ModelFile& file, const ModelFileOptions& options = {});

// A MuJoCo 3 attribute that MuJoCo 2.2 rejects and that places no frame, dropped for kinematics
// below MuJoCo 3 (with value: only when it has that value, e.g. integrator="implicitfast").
struct Mujoco3Attribute {
  std::string element, attribute, value;
};
const std::vector<Mujoco3Attribute>& mujoco3_physics_attributes();

// Compiles an already prepared model (load_model_file is prepare_model_file, then this).
ModelPtr compile_prepared(const PreparedModel& prepared);

// load_arm for a purpose: load_model_file (empty path: the embedded SO-101), then the chain;
// arm.notes are the loader's notes.
Arm load_arm(const std::string& model_path, const ChainSpec& spec, const ModelFileOptions& options);

}  // namespace armkin::mj
