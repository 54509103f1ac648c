// The model-file DOM behind armkin/model_io.hpp (internal; not installed): the tinyxml2 document
// of a ModelFile, the loader, MuJoCo's <include> splicing and the finite-number check. The MJCF
// text reader (mjcf_text.cpp) and the MuJoCo pre-edit step (mujoco/model_file.cpp) read a model
// through it; read_model_file (model_xml.cpp) is the one place that parses a model file.
#pragma once

#include <tinyxml2.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "armkin/model_io.hpp"

namespace armkin {

struct ModelFile::Dom {
  tinyxml2::XMLDocument doc;
  std::string path;
  std::filesystem::path dir;
  ModelFormat format = ModelFormat::kMjcf;
  std::vector<std::string> included;
  bool prepared = false;  // the MuJoCo pre-edit step has edited doc (it runs once)
};

namespace xml {

// The document of a ModelFile; its root is <mujoco> or <robot>, as file.format() says.
inline tinyxml2::XMLDocument& document(ModelFile& file) { return file.dom().doc; }
inline const tinyxml2::XMLDocument& document(const ModelFile& file) { return file.dom().doc; }

// "XML_ERROR_PARSING_TEXT at line 1".
std::string error_text(const tinyxml2::XMLDocument& doc);

// Loads path into doc; throws InputError "<what> is not XML (<error_text>)".
void load(tinyxml2::XMLDocument& doc, const std::string& path, const std::string& what);

// Called with each included file's <mujoco> root before it is spliced, and the file as written.
using IncludedFileCheck = std::function<void(tinyxml2::XMLElement* root, const std::string& file)>;

// MuJoCo's <include file>: every <include> under root is replaced by the children of the included
// file's <mujoco> root, recursively (an included file's own includes are spliced in it first).
// Paths are relative to the main model's directory, as MuJoCo resolves them. `model` names the
// main file in errors; `included` (if given) gets each file spliced, resolved, in order. Throws
// InputError for an <include> without a file, a missing file, one that is not XML or has no
// <mujoco> root, a file that includes itself, nesting deeper than kMaxIncludeDepth, or more than
// kMaxIncludedFiles files read or kMaxIncludedElements elements copied in all (a file included
// twice by a file included twice ... grows exponentially).
void splice_includes(tinyxml2::XMLElement* root, const std::filesystem::path& main_file, const std::string& model,
                     const IncludedFileCheck& check = {}, std::vector<std::string>* included = nullptr);
inline constexpr size_t kMaxIncludeDepth = 32;
inline constexpr size_t kMaxIncludedFiles = 1000;  // real models include a few dozen

// MJCF, per file (main and each included one, before splicing, so lines are the file's): the
// bounds and refusals of read_model_file (model_io.hpp) that one element shows: a <replicate>
// count, an hfield's or texture's size, a deformable or <attach>, a range that vanishes. `where`
// as for check_numbers.
void check_elements(const tinyxml2::XMLElement* root, const std::string& where);

// After splicing: bodies (URDF links) and <worldbody> elements, each counted times the replicate
// counts around it, against kMaxModelBodies and kMaxModelElements, and each replicate's product
// of counts against kMaxReplicas. `model` names the file.
void check_model_size(const tinyxml2::XMLElement* root, ModelFormat format, const std::string& model);

// A token that reads as a whole number in the C locale (whatever locale the caller set): MuJoCo
// and urdfdom read "nan", "-NaN", "inf", "Infinity" and overflow such as 1e999 as numbers.
bool parse_number(const std::string& token, double& value);

// Every number of every attribute under root (root included, <default>s too) must be finite;
// `where` names the file ("model 'a.xml'", "model 'a.xml', included file 'b.xml'"). Names,
// references and file names are text. Throws InputError naming the line, element and attribute.
void check_numbers(const tinyxml2::XMLElement* root, const std::string& where);

// Every element under e, depth first, parents before children, <default>s included.
template <class E, class F>
void for_each_element_all(E* e, const F& f) {
  for (E* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    f(c);
    for_each_element_all(c, f);
  }
}

}  // namespace xml
}  // namespace armkin
