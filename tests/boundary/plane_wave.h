// Helpers of the wave tests in this folder: a smooth plane pulse travelling
// down (towards -y) laid on the nodes as an initial condition, and the
// energy of the wave field.
#ifndef fdem_tests_boundary_plane_wave_h
#define fdem_tests_boundary_plane_wave_h

#include <fdem/driver/simulation.h>

#include <cmath>
#include <string>

namespace fdem_test
{
  // The displacement u(xi) = A sin^2(pi (xi - y1) / width) on
  // y1 <= xi <= y1 + width, zero elsewhere, of a plane wave
  // u(y, t) = u(y + c t) travelling towards -y with speed c, in the
  // displacement component `component` (0: x, a shear wave; 1: y, a
  // compression wave).
  struct DownGoingPulse
  {
    double       amplitude, y1, width, speed;
    unsigned int component;

    double
    displacement(const double xi) const
    {
      if (xi <= y1 || xi >= y1 + width)
        return 0;
      const double s = std::sin(M_PI * (xi - y1) / width);
      return amplitude * s * s;
    }

    // du/dt = c u'(xi).
    double
    velocity(const double xi) const
    {
      if (xi <= y1 || xi >= y1 + width)
        return 0;
      return speed * amplitude * M_PI / width *
             std::sin(2 * M_PI * (xi - y1) / width);
    }

    // Positions at t = 0 and the leap-frog velocities at t = -dt/2.
    void
    lay_on(fdem::Simulation &sim) const
    {
      auto        &s  = sim.state();
      const double dt = sim.time_step();
      for (std::size_t i = 0; i < s.n_nodes(); ++i)
        {
          const double u = displacement(s.Y[i]);
          const double v = velocity(s.Y[i] - 0.5 * dt * speed);
          (component == 0 ? s.x[i] : s.y[i]) += u;
          (component == 0 ? s.vx[i] : s.vy[i]) = v;
        }
    }
  };

  // Kinetic plus stored (elastic) energy of the model [J/m].
  inline double
  wave_energy(const fdem::Simulation &sim)
  {
    double E = sim.kinetic_energy();
    for (const auto &t : sim.energy_terms())
      if (t.kind == fdem::EnergyTerm::stored)
        E += t.value;
    return E;
  }

  // The value of an energy term by name (0 if absent).
  inline double
  energy_term(const fdem::Simulation &sim, const std::string &name)
  {
    for (const auto &t : sim.energy_terms())
      if (t.name == name)
        return t.value;
    return 0;
  }
} // namespace fdem_test

#endif
