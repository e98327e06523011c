#include <fdem/base/parallel.h>
#include <fdem/fe/gravity.h>

namespace fdem
{
  void
  Gravity::set_body(const NodalState  &s,
                    const unsigned int first,
                    const unsigned int n,
                    const double       gx,
                    const double       gy)
  {
    wx.resize(s.n_nodes(), 0.);
    wy.resize(s.n_nodes(), 0.);
    for (unsigned int i = first; i < first + n; ++i)
      {
        wx[i] = s.mass[i] * gx;
        wy[i] = s.mass[i] * gy;
      }
  }

  void
  Gravity::add_forces(NodalState &s, double)
  {
    parallel::for_range(wx.size(),
                        [&](const std::size_t i0, const std::size_t i1) {
                          for (std::size_t i = i0; i < i1; ++i)
                            {
                              s.fx[i] += wx[i];
                              s.fy[i] += wy[i];
                            }
                        });
  }

  void
  Gravity::energy(const NodalState &s, std::vector<EnergyTerm> &terms) const
  {
    double U = 0;
    for (std::size_t i = 0; i < wx.size(); ++i)
      U -= wx[i] * (s.x[i] - s.X[i]) + wy[i] * (s.y[i] - s.Y[i]);
    terms.push_back({"gravitational", U, EnergyTerm::stored});
  }
} // namespace fdem
