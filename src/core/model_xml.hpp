// The model-file DOM shared by every reader of model text (internal; not installed): loading a
// file with tinyxml2 and MuJoCo's <include> splicing. The text reader (mjcf_text.cpp) and the
// MuJoCo pre-edit step (mujoco/model_file.cpp) both read a model through it.
#pragma once

#include <tinyxml2.h>

#include <filesystem>
#include <functional>
#include <string>

namespace armkin::xml {

// "XML_ERROR_PARSING_TEXT at line 1".
std::string error_text(const tinyxml2::XMLDocument& doc);

// Loads path into doc; throws InputError "<what> is not XML (<error_text>)".
void load(tinyxml2::XMLDocument& doc, const std::string& path, const std::string& what);

// Called with each included file's <mujoco> root before it is spliced, and the file as written.
using IncludedFileCheck = std::function<void(tinyxml2::XMLElement* root, const std::string& file)>;

// MuJoCo's <include file>: every <include> under root is replaced by the children of the included
// file's <mujoco> root, recursively (an included file's own includes are spliced in it first).
// Paths are relative to the main model's directory, as MuJoCo resolves them. `model` names the
// main file in errors. Throws InputError for an <include> without a file, a missing file, one
// that is not XML or has no <mujoco> root, a file that includes itself, or nesting deeper than
// kMaxIncludeDepth.
void splice_includes(tinyxml2::XMLElement* root, const std::filesystem::path& main_file, const std::string& model,
                     const IncludedFileCheck& check = {});
inline constexpr size_t kMaxIncludeDepth = 32;

}  // namespace armkin::xml
