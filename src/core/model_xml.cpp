// The model-I/O layer (armkin/model_io.hpp, src/core/model_xml.hpp): the one parse of a model
// file, its format, the one <include> splicer and the finite-number check.
#include "model_xml.hpp"

#include <locale.h>

#include <algorithm>
#include <cctype>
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

long count_elements(const XMLElement* root) {
  long n = 0;
  for_each_element_all(root, [&](const XMLElement*) { ++n; });
  return n;
}

// What the splicer has copied in so far, against a diamond of includes that doubles at every level.
struct Copied {
  long elements = 0, files = 0;
};

// stack holds the files being spliced (canonical), against cycles.
void splice(XMLElement* parent, const fs::path& model_dir, std::vector<std::string>& stack, const std::string& model,
            const IncludedFileCheck& check, std::vector<std::string>* included, Copied& copied) {
  XMLDocument* doc = parent->GetDocument();
  for (XMLElement* c = parent->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();
    if (std::string_view(c->Name()) != "include") {
      splice(c, model_dir, stack, model, check, included, copied);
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
    if (++copied.files > static_cast<long>(kMaxIncludedFiles))
      throw InputError("model '" + model + "': its <include>s read more than " + std::to_string(kMaxIncludedFiles) +
                       " files (the last: '" + file + "'); armkin reads at most that many");
    XMLDocument sub;
    load(sub, p.string(), "included file");
    XMLElement* root = sub.RootElement();
    if (!root || std::string_view(root->Name()) != "mujoco")
      throw InputError("included file '" + p.string() + "' has no <mujoco> root element");
    if (check) check(root, file);
    if (included) included->push_back(p.lexically_normal().string());
    stack.push_back(key);
    splice(root, model_dir, stack, model, check, included, copied);
    stack.pop_back();
    copied.elements += count_elements(root);
    if (copied.elements > kMaxIncludedElements)
      throw InputError("model '" + model + "': its <include>s copy in more than " + std::to_string(kMaxIncludedElements) +
                       " elements (the last: '" + file + "'); armkin loads at most that many");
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
  Copied copied;
  splice(root, fs::absolute(main_file).parent_path(), stack, model, check, included, copied);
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

namespace {

std::string line_of(const XMLElement* e) {
  return e->GetLineNum() > 0 ? " line " + std::to_string(e->GetLineNum()) : " (in an included file)";
}

// The whitespace-separated numbers of a value; false when one is not a number.
bool numbers_of(const char* value, std::vector<double>& out) {
  out.clear();
  std::string token;
  for (const char* p = value;; ++p) {
    if (*p && !std::isspace(static_cast<unsigned char>(*p))) {
      token += *p;
      continue;
    }
    double v = 0;
    if (!token.empty() && !parse_number(token, v)) return false;
    if (!token.empty()) out.push_back(v);
    token.clear();
    if (!*p) return true;
  }
}

// A whole number of e's attribute (clamped to +-1e15), `otherwise` when absent, and 0 when it is
// not one whole number ("1.5", "2 3", "many"): what the bounds read as nothing, or refuse as a count.
long whole(const XMLElement* e, const char* attribute, long otherwise) {
  const char* v = e->Attribute(attribute);
  std::vector<double> n;
  if (!v) return otherwise;
  if (!numbers_of(v, n) || n.size() != 1 || n[0] != std::floor(n[0])) return 0;
  return n[0] > 1e15 ? 1000000000000000L : n[0] < -1e15 ? -1000000000000000L : static_cast<long>(n[0]);
}

// Ranges that MuJoCo drops in silence when lower is not below upper (autolimits, limited="auto"):
// a joint's then moves without limit.
constexpr const char* kRangeAttributes[] = {"range", "ctrlrange", "forcerange", "actrange", "actuatorfrcrange"};

void check_range(const XMLElement* e, const char* attribute, const std::string& where) {
  const char* value = e->Attribute(attribute);
  std::vector<double> v;
  if (!value || !numbers_of(value, v) || v.size() != 2) return;  // one number (a light's range) or not numbers
  const std::string head = where + line_of(e) + ": " + element_label(e) + " " + attribute + " \"" + value + "\"";
  if (v[0] > v[1])
    throw InputError(head + " has lower " + number_text(v[0]) + " above upper " + number_text(v[1]) +
                     "; an empty range has no pose (MuJoCo would drop it in silence, leaving no limit)");
  if (v[0] == v[1] && v[0] != 0)
    throw InputError(head + " is a single value; give lower below upper (\"0 0\" means no range)");
}

}  // namespace

void check_elements(const XMLElement* root, const std::string& where) {
  for_each_element_all(root, [&](const XMLElement* e) {
    const std::string tag = e->Name();
    const auto at = [&] { return where + line_of(e) + ": "; };
    if (tag == "composite" || tag == "flexcomp" || tag == "flex")
      throw InputError(at() + "<" + tag + "> makes a deformable object of many bodies, which armkin does not load "
                       "(it reads rigid arms); remove it");
    const XMLElement* parent = e->Parent() ? e->Parent()->ToElement() : nullptr;
    if (tag == "attach" || (tag == "model" && parent && std::string_view(parent->Name()) == "asset"))
      throw InputError(at() + "<" + tag + "> brings in another model file, which armkin does not read; "
                       "put its bodies in this file or an <include>d one");
    if (tag == "replicate") {
      const long count = whole(e, "count", 1);
      if (e->Attribute("count") && (count < 1 || count > kMaxReplicas))
        throw InputError(at() + "<replicate count=\"" + attr(e, "count") + "\">: the count must be from 1 to " +
                         std::to_string(kMaxReplicas));
    }
    const auto cells = [&](const char* a, const char* b, long faces, const std::string& what) {
      const long x = whole(e, a, 0), y = whole(e, b, 0);
      if (x > 0 && y > 0 && static_cast<double>(x) * static_cast<double>(y) * faces > static_cast<double>(kMaxAssetCells))
        throw InputError(at() + "<" + tag + "> " + a + " " + std::to_string(x) + " x " + b + " " + std::to_string(y) +
                         (faces > 1 ? " x 6 faces" : "") + " makes more " + what + " than armkin loads (" +
                         std::to_string(kMaxAssetCells) + ")");
    };
    if (tag == "hfield") cells("nrow", "ncol", 1, "height samples");
    if (tag == "texture" && e->Attribute("builtin")) {
      const std::string type = attr(e, "type");
      cells("width", "height", type == "cube" || type == "skybox" ? 6 : 1, "texels");
    }
    if (tag == "mesh" && e->Attribute("builtin") && e->Attribute("params")) {
      const std::string builtin = attr(e, "builtin");
      std::vector<double> params;
      numbers_of(e->Attribute("params"), params);
      const size_t resolutions = builtin == "plate" || builtin == "wedge" ? 2 : 1;
      for (size_t k = 0; k < std::min(resolutions, params.size()); ++k)
        if (params[k] > kMaxMeshResolution)
          throw InputError(at() + "<mesh builtin=\"" + builtin + "\"> params \"" + attr(e, "params") + "\": a resolution of " +
                           number_text(params[k]) + " makes too many vertices; armkin loads at most " +
                           std::to_string(kMaxMeshResolution));
    }
    for (const char* a : kRangeAttributes) check_range(e, a, where);
  });
}

namespace {

struct SizeCount {
  long bodies = 0, elements = 0;
  const XMLElement* over = nullptr;  // the innermost replicate under which a bound was first passed
};

long times(long a, long b) { return static_cast<double>(a) * static_cast<double>(b) > 1e15 ? 1000000000000000L : a * b; }

void count_size(const XMLElement* e, long copies, const XMLElement* replicate, const std::string& model, SizeCount& n) {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    long inner = copies;
    const XMLElement* around = replicate;
    if (std::string_view(c->Name()) == "replicate") {
      inner = times(copies, std::max(1L, whole(c, "count", 1)));
      around = c;
      if (inner > kMaxReplicas)
        throw InputError("model '" + model + "'" + line_of(c) + ": <replicate count=\"" + attr(c, "count") +
                         "\"> inside others makes " + std::to_string(inner) + " copies (the product of the counts); "
                         "armkin loads at most " + std::to_string(kMaxReplicas));
    }
    const std::string_view tag = c->Name();
    n.elements += tag == "replicate" ? 0 : inner;  // a replicate compiles to its copies, not to an object
    n.bodies += tag == "body" ? inner : 0;
    if (!n.over && around && (n.elements > kMaxModelElements || n.bodies > kMaxModelBodies)) n.over = around;
    count_size(c, inner, around, model, n);
  }
}

}  // namespace

void check_model_size(const XMLElement* root, ModelFormat format, const std::string& model) {
  if (format == ModelFormat::kUrdf) {
    long links = 0;
    for_each_element_all(root, [&](const XMLElement* e) { links += std::string_view(e->Name()) == "link"; });
    if (links > kMaxModelBodies)
      throw InputError("model '" + model + "' has " + std::to_string(links) + " <link> elements; armkin loads at most " +
                       std::to_string(kMaxModelBodies));
    return;
  }
  SizeCount n;
  for (const XMLElement* w = root->FirstChildElement("worldbody"); w; w = w->NextSiblingElement("worldbody"))
    count_size(w, 1, nullptr, model, n);
  const std::string replicated =
      n.over ? " (each counted times the <replicate> counts around it; over the bound inside <replicate count=\"" +
                   attr(n.over, "count") + "\">" + line_of(n.over) + ")"
             : "";
  if (n.bodies > kMaxModelBodies)
    throw InputError("model '" + model + "' has " + std::to_string(n.bodies) + " <body> elements" + replicated +
                     "; armkin loads at most " + std::to_string(kMaxModelBodies));
  if (n.elements > kMaxModelElements)
    throw InputError("model '" + model + "' has " + std::to_string(n.elements) + " elements in <worldbody>" + replicated +
                     "; armkin loads at most " + std::to_string(kMaxModelElements));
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
    xml::check_elements(root, "model '" + path + "'");
    xml::splice_includes(
        root, path, path,
        [&](XMLElement* included, const std::string& file) {
          const std::string where = "model '" + path + "', included file '" + file + "'";
          xml::check_numbers(included, where);
          xml::check_elements(included, where);
        },
        &dom->included);
  } else {
    dom->format = ModelFormat::kUrdf;
  }
  xml::check_model_size(root, dom->format, path);
  return ModelFile(std::move(dom));
}

}  // namespace armkin
