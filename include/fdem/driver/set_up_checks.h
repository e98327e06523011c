#ifndef fdem_driver_set_up_checks_h
#define fdem_driver_set_up_checks_h

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fdem
{
  class Body;
  struct NodalState;

  // Geometry checks of a scene at t = 0, run at set-up before any work
  // (doc/robustness.md, "Refused at set-up"). Each throws InputError with
  // the file, what is wrong and where.

  // The element with the shortest wave transit time (its thickness across
  // its longest edge over the P-wave speed), described for a message:
  // "element <tag> of body '<b>' at (x, y), <h> m thick across an edge of
  // <L> m". What makes a stable-step estimate fail is usually this sliver.
  std::string
  thinnest_element(const std::vector<std::unique_ptr<Body>> &bodies,
                   const NodalState                         &s);

  // A rigid wall (its segments) must not pass through the interior of a
  // cell at the start: bodies may rest on a wall, not be cut by it.
  void
  check_wall_against_bodies(
    const std::vector<std::unique_ptr<Body>>                &bodies,
    const NodalState                                        &s,
    const std::string                                       &wall,
    const std::vector<std::array<std::array<double, 2>, 2>> &segments,
    const std::string                                       &file);

  // A point given by the scene (a probe, a seismic source point) must lie
  // in the mesh, or within half a cell of it (on its boundary): otherwise
  // the nearest node would be taken silently. `what` names the entry;
  // body < 0: any body.
  void
  check_point_in_mesh(const std::vector<std::unique_ptr<Body>> &bodies,
                      const NodalState                         &s,
                      double                                    x,
                      double                                    y,
                      int                                       body,
                      const std::string                        &what,
                      const std::string                        &file);
} // namespace fdem

#endif
