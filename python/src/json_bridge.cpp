#include "json_bridge.hpp"

#include "array_input.hpp"

namespace py = pybind11;

namespace ilosa::python {

nlohmann::json to_json(py::handle object, const std::string& name) {
  std::string text;
  try {
    text = py::module_::import("json")
               .attr("dumps")(object, py::arg("allow_nan") = false)
               .cast<std::string>();
  } catch (const py::error_already_set& e) {
    value_error(name + ": not representable as JSON (" + std::string(e.what()) + ")");
  }
  return nlohmann::json::parse(text);
}

py::object from_json(const nlohmann::json& document) {
  return py::module_::import("json").attr("loads")(document.dump());
}

py::object from_json(const nlohmann::ordered_json& document) {
  return py::module_::import("json").attr("loads")(document.dump());
}

}  // namespace ilosa::python
