#include "file_io.hpp"

#include "armkin/mujoco/model.hpp"

namespace armkin::cli {

std::vector<InputFile> model_inputs(const std::string& label, const std::string& model) {
  return model_input_files(label, model.empty() ? mj::default_model_path() : model);
}

}  // namespace armkin::cli
