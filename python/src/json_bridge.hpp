#pragma once
// Python objects <-> nlohmann::json, through Python's json module: configs come in as dicts,
// summaries and metrics go out as dicts. The documents are small (configs, summaries), so the
// text round trip costs nothing that matters and keeps the JSON rules (numbers, nesting) exact.
#include <string>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

namespace ilosa::python {

/// A dict/list/number/str/bool/None as JSON; anything json.dumps rejects is a ValueError naming
/// `name`.
nlohmann::json to_json(pybind11::handle object, const std::string& name);
pybind11::object from_json(const nlohmann::json& document);
pybind11::object from_json(const nlohmann::ordered_json& document);

}  // namespace ilosa::python
