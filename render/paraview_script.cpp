#include "render/paraview_script.hpp"

#include <string>

#include <nlohmann/json.hpp>

#include "common/text_file.hpp"

namespace riprap::render {

const std::string& paraview_py_template();  // generated from templates/paraview.py

std::filesystem::path write_paraview_script(const std::filesystem::path& dir) {
  std::string text = paraview_py_template();
  const std::string mark = "__RUN_DIR__";
  // A JSON string literal is a valid Python string literal (same escapes).
  const std::string literal = nlohmann::json(std::filesystem::absolute(dir).string()).dump();
  for (std::size_t i = 0; (i = text.find(mark, i)) != std::string::npos; i += literal.size())
    text.replace(i, mark.size(), literal);
  const auto path = dir / "paraview.py";
  write_text_atomic(path, text);
  return path;
}

}  // namespace riprap::render
