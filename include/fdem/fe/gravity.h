#ifndef fdem_fe_gravity_h
#define fdem_fe_gravity_h

#include <fdem/base/force_contributor.h>

#include <string>
#include <vector>

namespace fdem
{
  // Body force of gravity on the lumped nodal masses, f = m g (times the
  // body's gravity factor, zero in a base region). Its potential energy is
  // -sum m g . (x - X), measured from the reference configuration.
  class Gravity : public ForceContributor
  {
  public:
    // Sets the weight of nodes [first, first + n) from their masses.
    void
    set_body(const NodalState &s,
             unsigned int      first,
             unsigned int      n,
             double            gx,
             double            gy);

    std::string
    name() const override
    {
      return "gravity";
    }

    void
    add_forces(NodalState &s, double dt) override;

    // The weights: the integrator starts the sum of the forces from them.
    bool
    constant_load(const std::vector<double> *&fx,
                  const std::vector<double> *&fy) const override
    {
      fx = &wx;
      fy = &wy;
      return true;
    }

    void
    energy(const NodalState &s, std::vector<EnergyTerm> &terms) const override;

    const std::vector<double> &
    weight_x() const
    {
      return wx;
    }
    const std::vector<double> &
    weight_y() const
    {
      return wy;
    }

  private:
    std::vector<double> wx, wy;
  };
} // namespace fdem

#endif
