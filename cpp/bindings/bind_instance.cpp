#include <pybind11/stl.h>

#include "bindings.hpp"
#include "mlcbs/error.hpp"
#include "mlcbs/grid.hpp"
#include "mlcbs/instance.hpp"

namespace py = pybind11;

namespace mlcbs::python {

namespace {
using XY = std::pair<int, int>;

std::vector<XY> to_xy(const Grid& grid, const std::vector<int>& cells) {
  std::vector<XY> out;
  out.reserve(cells.size());
  for (int v : cells) out.emplace_back(grid.x(v), grid.y(v));
  return out;
}

std::vector<int> to_cells(const Grid& grid, const std::vector<XY>& xy, const char* role) {
  std::vector<int> out;
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const auto [x, y] = xy[i];
    if (!grid.in_bounds(x, y))
      throw InputError("<agents>", 0, std::string(role) + " (" + std::to_string(x) + "," + std::to_string(y) +
                                          ") of agent " + std::to_string(i) + " is outside the map");
    out.push_back(grid.id(x, y));
  }
  return out;
}
}  // namespace

void bind_instance(py::module_& m) {
  py::class_<Grid, std::shared_ptr<Grid>>(m, "Grid", "A MovingAI grid map (x = column, y = row).")
      .def_static("load", [](const std::string& path) { return std::make_shared<Grid>(Grid::load(path)); },
                  py::arg("path"), "Read a .map file; raises InputError (a ValueError) on bad input.")
      .def_static("from_rows",
                  [](const std::vector<std::string>& rows, const std::string& name) {
                    return std::make_shared<Grid>(Grid::from_rows(rows, name));
                  },
                  py::arg("rows"), py::arg("name") = "<rows>")
      .def_property_readonly("width", &Grid::width)
      .def_property_readonly("height", &Grid::height)
      .def_property_readonly("path", &Grid::path)
      .def_property_readonly("num_passable", &Grid::num_passable)
      .def("passable", [](const Grid& g, int x, int y) { return g.in_bounds(x, y) && g.passable(g.id(x, y)); },
           py::arg("x"), py::arg("y"))
      .def("distance", [](const Grid& g, XY a, XY b) {
             if (!g.in_bounds(a.first, a.second) || !g.in_bounds(b.first, b.second))
               throw InputError(g.path(), 0, "distance query outside the map");
             const int d = g.distances_from(g.id(a.first, a.second))[g.id(b.first, b.second)];
             return d >= Grid::kUnreachable ? py::object(py::none()) : py::object(py::int_(d));
           }, py::arg("a"), py::arg("b"), "4-connected distance, None when unreachable.");

  py::class_<Instance>(m, "Instance", "A grid and k agents with distinct starts and distinct goals.")
      .def_static("load", &Instance::load, py::arg("map_path"), py::arg("scen_path"), py::arg("k"),
                  "The first k agents of a .scen file on a .map file.")
      .def_static("from_scen",
                  [](std::shared_ptr<Grid> grid, const std::string& scen, int k) {
                    return Instance::from_scen(std::move(grid), scen, k);
                  },
                  py::arg("grid"), py::arg("scen_path"), py::arg("k"))
      .def_static("random",
                  [](std::shared_ptr<Grid> grid, int k, std::uint64_t seed) {
                    return Instance::random(std::move(grid), k, seed);
                  },
                  py::arg("grid"), py::arg("k"), py::arg("seed"),
                  "k agents paired at random in the largest connected component (the paper's protocol).")
      .def_static("from_agents",
                  [](std::shared_ptr<Grid> grid, const std::vector<XY>& starts, const std::vector<XY>& goals) {
                    const Grid& g = *grid;
                    return Instance::from_cells(std::move(grid), to_cells(g, starts, "start"),
                                                to_cells(g, goals, "goal"));
                  },
                  py::arg("grid"), py::arg("starts"), py::arg("goals"), "Agents from (x, y) starts and goals.")
      .def_property_readonly("grid", [](const Instance& i) { return std::const_pointer_cast<Grid>(i.grid_ptr()); })
      .def_property_readonly("num_agents", &Instance::num_agents)
      .def_property_readonly("starts", [](const Instance& i) { return to_xy(i.grid(), i.starts()); })
      .def_property_readonly("goals", [](const Instance& i) { return to_xy(i.grid(), i.goals()); })
      .def_property_readonly("source", &Instance::source)
      .def("write_scen", &Instance::write_scen, py::arg("path"), py::arg("map_name"),
           "Write a .scen file; refuses to overwrite an existing file.")
      .def("__repr__", [](const Instance& i) {
        return "<Instance " + i.grid().path() + " k=" + std::to_string(i.num_agents()) + " from " + i.source() + ">";
      });
}

}  // namespace mlcbs::python
