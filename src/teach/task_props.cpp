#include "teach/task_props.hpp"

namespace ilosa::teach {
namespace {

nlohmann::json prop(const char* name, const char* kind, const Eigen::Vector3d& size,
                    const Eigen::Vector3d& position, const char* frame, const char* color) {
  return {{"name", name},
          {"kind", kind},
          {"size", {size.x(), size.y(), size.z()}},
          {"pose", {position.x(), position.y(), position.z(), 1.0, 0.0, 0.0, 0.0}},
          {"frame", frame},
          {"color", color}};
}

// A tool held along the TCP frame's z (which points out of the hand), ending `length` beyond it.
nlohmann::json held_tool(const char* name, double radius, double length, const char* color) {
  return prop(name, "cylinder", {radius, 0.5 * length, 0}, {0, 0, 0.5 * length - 0.02}, "tcp",
              color);
}

}  // namespace

nlohmann::json task_props(const tasks::Task& task) {
  const tasks::TaskParameters& p = task.parameters();
  nlohmann::json out = nlohmann::json::array();
  const std::string name = task.name();
  if (name == "unplug") {
    const double depth = p.get("socket_depth_m");
    const Eigen::Vector3d seat(p.get("socket_x_m"), p.get("socket_y_m"), p.get("socket_z_m"));
    out.push_back(prop("socket", "brick", {0.04, 0.04, 0.03},
                       seat - Eigen::Vector3d(0, 0, depth + 0.03), "world", "#5b8def"));
    out.push_back(held_tool("plug", 0.011, depth + 0.02, "#f2f2f2"));
  } else if (name == "insert-plug") {
    const Eigen::Vector3d hole(p.get("hole_x_m"), p.get("hole_y_m"), p.get("face_z_m"));
    out.push_back(prop("socket", "brick", {0.05, 0.05, 0.02}, hole - Eigen::Vector3d(0, 0, 0.02),
                       "world", "#5b8def"));
    out.push_back(prop("hole", "cylinder", {0.008 + p.get("tolerance_m"), 0.001, 0},
                       hole + Eigen::Vector3d(0, 0, 0.0005), "world", "#101418"));
    out.push_back(held_tool("plug", 0.008, p.get("tip_offset_m") + 0.02, "#f2f2f2"));
  } else if (name == "wipe-board") {
    const Eigen::Vector3d centre(p.get("board_center_x_m"), p.get("board_center_y_m"),
                                 p.get("board_surface_z_m"));
    out.push_back(prop("board", "brick",
                       {p.get("board_half_size_x_m"), p.get("board_half_size_y_m"), 0.01},
                       centre - Eigen::Vector3d(0, 0, 0.01), "world", "#e8e4d8"));
    out.push_back(prop("target area", "brick",
                       {p.get("area_half_size_x_m"), p.get("area_half_size_y_m"), 0.0008},
                       centre + Eigen::Vector3d(0, 0, 0.0008), "world", "#d46a6a"));
    if (p.get("obstacle") > 0.5) {
      const double y = centre.y() + p.get("obstacle_offset_y_m") + 0.05;
      out.push_back(prop("shelf", "brick", {p.get("board_half_size_x_m"), 0.05, 0.01},
                         {centre.x(), y, centre.z() + p.get("obstacle_clearance_m") + 0.01},
                         "world", "#9b6bd6"));
    }
    out.push_back(
        held_tool("sponge", p.get("pad_radius_m"), p.get("pad_offset_m") + 0.02, "#ffd84a"));
  }
  return out;
}

}  // namespace ilosa::teach
