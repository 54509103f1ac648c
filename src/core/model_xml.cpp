// The model-I/O layer (armkin/model_io.hpp, src/core/model_xml.hpp): the one parse of a model
// file, its format, the one <include> splicer and the finite-number check.
#include "model_xml.hpp"

#include <locale.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <string_view>
#include <system_error>
#include <utility>

#include "armkin/error.hpp"
#include "armkin/files.hpp"
#include "armkin/text.hpp"

namespace armkin {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

namespace {
constexpr EnumName<ModelFormat> kModelFormatNames[] = {{ModelFormat::kMjcf, "MJCF"}, {ModelFormat::kUrdf, "URDF"}};
}  // namespace

std::string format_name(ModelFormat format) { return name_of(kModelFormatNames, format); }

ModelFile::ModelFile(std::unique_ptr<Dom> dom) : dom_(std::move(dom)) {}
ModelFile::~ModelFile() = default;
ModelFile::ModelFile(ModelFile&&) noexcept = default;
ModelFile& ModelFile::operator=(ModelFile&&) noexcept = default;
const std::string& ModelFile::path() const { return dom_->path; }
const fs::path& ModelFile::dir() const { return dom_->dir; }
ModelFormat ModelFile::format() const { return dom_->format; }
const std::vector<std::string>& ModelFile::included() const { return dom_->included; }

namespace xml {

std::string error_text(const XMLDocument& doc) {
  return std::string(doc.ErrorName()) + (doc.ErrorLineNum() > 0 ? " at line " + std::to_string(doc.ErrorLineNum()) : "");
}

void load(XMLDocument& doc, const std::string& path, const std::string& what) {
  const std::string text = read_regular_file(path, what);
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(what + " '" + path + "' is not XML (" + error_text(doc) + ")");
}

namespace {

// stack holds the files being spliced (canonical), against cycles.
void splice(XMLElement* parent, const fs::path& model_dir, std::vector<std::string>& stack, const std::string& model,
            const IncludedFileCheck& check, std::vector<std::string>* included) {
  XMLDocument* doc = parent->GetDocument();
  for (XMLElement* c = parent->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();
    if (std::string_view(c->Name()) != "include") {
      splice(c, model_dir, stack, model, check, included);
      c = next;
      continue;
    }
    const char* attribute = c->Attribute("file");
    const std::string file = attribute ? attribute : "";
    if (file.empty()) throw InputError("model '" + model + "': an <include> without a file attribute");
    const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : model_dir / file;
    const std::string kind = file_kind(p);
    if (kind.empty())
      throw InputError("model '" + model + "' includes '" + file + "', which was not found (looked for " +
                       p.lexically_normal().string() + ")");
    if (kind != "a regular file")  // never opened: a FIFO would hang the read
      throw InputError("model '" + model + "' includes '" + file + "', which is not a regular file: it is " + kind);
    const std::string key = fs::weakly_canonical(p).string();
    if (std::find(stack.begin(), stack.end(), key) != stack.end())
      throw InputError("model '" + model + "' includes '" + file + "' within itself");
    if (stack.size() > kMaxIncludeDepth)
      throw InputError("model '" + model + "': <include> nested more than " + std::to_string(kMaxIncludeDepth) + " deep");
    XMLDocument sub;
    load(sub, p.string(), "included file");
    XMLElement* root = sub.RootElement();
    if (!root || std::string_view(root->Name()) != "mujoco")
      throw InputError("included file '" + p.string() + "' has no <mujoco> root element");
    if (check) check(root, file);
    if (included) included->push_back(p.lexically_normal().string());
    stack.push_back(key);
    splice(root, model_dir, stack, model, check, included);
    stack.pop_back();
    tinyxml2::XMLNode* after = c;
    for (const tinyxml2::XMLNode* s = root->FirstChild(); s; s = s->NextSibling())
      after = parent->InsertAfterChild(after, s->DeepClone(doc));
    parent->DeleteChild(c);
    c = next;
  }
}

// Attributes whose values are names, references to other elements, file paths or the URDF joint
// type: text, never numbers, so a body named "nan" or a mesh file "inf" is not refused. The
// same attribute names in MJCF and URDF; every other attribute is read as numbers.
bool is_text_attribute(std::string_view element, std::string_view attribute) {
  static const std::set<std::string_view> text{
      "name", "class", "childclass", "model", "prefix", "type",
      // MJCF references
      "body", "body1", "body2", "joint", "joint1", "joint2", "jointinparent", "geom", "geom1", "geom2", "site",
      "tendon", "tendon1", "tendon2", "actuator", "mesh", "material", "texture", "hfield", "skin", "cranksite",
      "slidersite", "sidesite", "refsite", "objname", "refname", "target", "plugin", "instance",
      // files and directories
      "file", "fileback", "filedown", "filefront", "fileleft", "fileright", "fileup", "meshdir", "texturedir",
      "assetdir", "content_type",
      // URDF: link references, mesh files, Gazebo's references
      "link", "filename", "reference"};
  if (attribute.find(':') != std::string_view::npos) return true;  // xmlns:xacro and other namespaces
  return text.count(attribute) > 0 || (element == "text" && attribute == "data");
}

std::string attr(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

// "body 'l2'"; an element without a name after its nearest named (or default) ancestor: "joint
// 'shoulder' origin", "default class 'arm' joint", "body 'l2' inertial"; else after its parent:
// "worldbody geom".
std::string element_label(const XMLElement* e) {
  const auto own = [](const XMLElement* x) -> std::string {
    const std::string tag = x->Name();
    if (tag == "default") return "default class '" + (x->Attribute("class") ? attr(x, "class") : "main") + "'";
    return x->Attribute("name") ? tag + " '" + attr(x, "name") + "'" : "";
  };
  if (const std::string s = own(e); !s.empty()) return s;
  const auto up = [](const XMLElement* x) { return x->Parent() ? x->Parent()->ToElement() : nullptr; };
  for (const XMLElement* a = up(e); a; a = up(a))
    if (const std::string s = own(a); !s.empty()) return s + " " + e->Name();
  return up(e) ? std::string(up(e)->Name()) + " " + e->Name() : std::string(e->Name());
}

}  // namespace

void splice_includes(XMLElement* root, const fs::path& main_file, const std::string& model,
                     const IncludedFileCheck& check, std::vector<std::string>* included) {
  std::vector<std::string> stack{fs::weakly_canonical(main_file).string()};
  splice(root, fs::absolute(main_file).parent_path(), stack, model, check, included);
}

bool parse_number(const std::string& token, double& value) {
  static const locale_t c_locale = newlocale(LC_ALL_MASK, "C", nullptr);
  const char* begin = token.c_str();
  char* end = nullptr;
  value = c_locale ? strtod_l(begin, &end, c_locale) : std::strtod(begin, &end);
  return end != begin && *end == '\0';
}

// MuJoCo 2.2.2 turns a whole vector into zeros when its first entry is nan (with only a
// warning) and takes inf silently, so a frame offset could vanish before any check on the
// compiled model saw it.
void check_numbers(const XMLElement* root, const std::string& where) {
  const auto check = [&](const XMLElement* e) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      if (is_text_attribute(e->Name(), a->Name())) continue;
      const std::string value = a->Value();
      std::vector<std::string> tokens;
      for (size_t i = value.find_first_not_of(" \t\r\n"); i != std::string::npos;) {
        const size_t j = value.find_first_of(" \t\r\n", i);
        tokens.push_back(value.substr(i, j == std::string::npos ? std::string::npos : j - i));
        i = j == std::string::npos ? j : value.find_first_not_of(" \t\r\n", j);
      }
      for (size_t k = 0; k < tokens.size(); ++k) {
        double v = 0;
        if (!parse_number(tokens[k], v) || std::isfinite(v)) continue;  // a keyword, or a good number
        const std::string shown = value.size() <= 48 ? value : value.substr(0, 45) + "...";
        throw InputError(where + " line " + std::to_string(e->GetLineNum()) + ": " + element_label(e) + " " + a->Name() +
                         " is not finite (\"" + shown + "\"" +
                         (tokens.size() > 1 ? ", entry " + std::to_string(k + 1) + " is " + tokens[k] : "") +
                         "); every number in a model file must be finite");
      }
    }
  };
  check(root);
  for_each_element_all(root, check);
}

}  // namespace xml

ModelFile read_model_file(const std::string& path) {
  const std::string text = read_regular_file(path, "model file");
  auto dom = std::make_unique<ModelFile::Dom>();
  dom->path = path;
  dom->dir = fs::absolute(path).parent_path();
  XMLDocument& doc = dom->doc;
  const std::string neither = "model '" + path + "' is neither MJCF nor URDF";
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    // A broken MJCF or URDF is named as such; anything else is neither.
    const std::string_view head = std::string_view(text).substr(0, 4096);
    for (const auto& [tag, format] : {std::pair{"<mujoco", ModelFormat::kMjcf}, std::pair{"<robot", ModelFormat::kUrdf}})
      if (head.find(tag) != std::string::npos)
        throw InputError("model '" + path + "' looks like " + format_name(format) + " but is not well-formed XML (" +
                         xml::error_text(doc) + ")");
    throw InputError(neither + ": it is not XML (" + xml::error_text(doc) + ")");
  }
  XMLElement* root = doc.RootElement();
  const std::string name = root ? root->Name() : "";
  if (name != "mujoco" && name != "robot")
    throw InputError(neither + ": its root element is <" + name + ">, not <mujoco> (MJCF) or <robot> (URDF)");
  xml::check_numbers(root, "model '" + path + "'");
  if (name == "mujoco") {
    dom->format = ModelFormat::kMjcf;
    xml::splice_includes(
        root, path, path,
        [&](XMLElement* included, const std::string& file) {
          xml::check_numbers(included, "model '" + path + "', included file '" + file + "'");
        },
        &dom->included);
  } else {
    dom->format = ModelFormat::kUrdf;
  }
  return ModelFile(std::move(dom));
}

}  // namespace armkin
