// The model-I/O layer's one entry: a model file (MJCF or URDF) parsed once into one document,
// with its includes spliced. Every reader of model text takes it: the MJCF text reader
// (mjcf_text.hpp), the MuJoCo loader's pre-edit step (mujoco/model_file.hpp), and, for URDF, the
// urdfdom reader (urdf.hpp), which keeps urdfdom's own parser but takes its format from here.
// The format is decided here and nowhere else. No MuJoCo, and no tinyxml2 in this header (the
// document is internal: src/core/model_xml.hpp).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace armkin {

// Told apart by the root element (<mujoco> or <robot>), not by the file name.
enum class ModelFormat { kMjcf, kUrdf };

// "MJCF" or "URDF".
std::string format_name(ModelFormat format);

// A model file read once: the tinyxml2 document (MJCF: every <include> spliced in place, as
// MuJoCo does) and what was learnt reading it. Move-only. The MuJoCo pre-edit step edits the
// document in place (prepare_model_file, once per ModelFile); its edits change nothing the MJCF
// text reader reads (they drop or rewrite only what places no frame).
class ModelFile {
 public:
  struct Dom;  // the document itself: src/core/model_xml.hpp
  explicit ModelFile(std::unique_ptr<Dom> dom);
  ~ModelFile();
  ModelFile(ModelFile&&) noexcept;
  ModelFile& operator=(ModelFile&&) noexcept;

  const std::string& path() const;               // the file as given
  const std::filesystem::path& dir() const;      // its directory, absolute (includes and meshes are relative to it)
  ModelFormat format() const;
  const std::vector<std::string>& included() const;  // the files spliced in, resolved, in splice order
  Dom& dom() { return *dom_; }
  const Dom& dom() const { return *dom_; }

 private:
  std::unique_ptr<Dom> dom_;
};

// What a model may make MuJoCo build, checked in the text before MuJoCo compiles it: MuJoCo's
// compile time grows much faster than the file (2000 links: 76 s; one <replicate count="10000">
// of 300 bytes: 93 s, an empty one of count 100000: 47 s). Each element of <worldbody> is
// counted times the product of the <replicate> counts around it (nested ones multiply).
inline constexpr long kMaxModelBodies = 1000;     // <body> (URDF <link>) elements, multiplied
inline constexpr long kMaxModelElements = 20000;  // every element under <worldbody>, multiplied
inline constexpr long kMaxReplicas = kMaxModelBodies;  // the product of the replicate counts around anything
inline constexpr long kMaxIncludedElements = 100000;   // elements the <include> splicer copies in all
inline constexpr long kMaxAssetCells = 1L << 24;  // hfield nrow x ncol; texture width x height (x 6 for a cube)
// A builtin <mesh>'s resolution (the first params entry; plate and wedge: the first two); the
// vertices grow as its square (MuJoCo 4.2, supersphere 100: 0.4 s, 200: 2.2 s, 1000: 43 s).
inline constexpr long kMaxMeshResolution = 100;

// Reads path with tinyxml2 and tells MJCF from URDF by its root element; splices an MJCF's
// <include>s. Every number in every attribute of the text (and of each included file, before it
// is spliced) must be finite, since MuJoCo's parser zeroes or keeps nan and inf silently. Throws
// InputError, one line: a missing path or a directory, a file that is not XML ("looks like MJCF
// but is not well-formed XML" when it starts like one), a root other than <mujoco> or <robot>
// ("is neither MJCF nor URDF"), a number that is not finite (names, references and file names
// are text), and an <include> without a file, missing, not MJCF, including itself or nested
// deeper than 32, or includes that read 1000 files or copy kMaxIncludedElements elements.
// Also the bounds above (a <replicate> count not from 1 to kMaxReplicas; an hfield or texture
// over kMaxAssetCells; a builtin mesh over kMaxMeshResolution), <composite>, <flexcomp>, <flex> (deformables, many bodies each),
// <attach> and an <asset> <model> (another model file, not read here), and a range (joint range,
// ctrlrange, forcerange, actrange, actuatorfrcrange, in defaults too) whose lower is above its
// upper or equal to it but not 0 0 (MuJoCo's "no range"): under autolimits MuJoCo compiles such
// a joint as unlimited, in silence.
ModelFile read_model_file(const std::string& path);

}  // namespace armkin
