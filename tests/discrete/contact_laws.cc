// The contact laws on their own (discrete/contact_laws.h): the Coulomb
// stick spring with its return mapping (elastic step, slip at the cap,
// rescaling at a new stiffness, no cap while held) and the unloading
// factor of the impact law of Lisjak & Grasselli (2010); the law built
// from a scene's parameters (ContactLaw::from) and what the kernel asks it.
#include <fdem/discrete/contact_laws.h>

#include "../tests.h"

#include <cmath>

namespace
{
  bool
  near(const double a, const double b)
  {
    return std::abs(a - b) <= 1e-12 * std::max(1., std::abs(b));
  }
} // namespace

int
main()
{
  using fdem::TangentialSpring;
  fdem_test::Log log;
  auto           r = TangentialSpring::update(0, 0, 100, 0.01, 5, false);
  log.check_true("a new spring moved 0.01 m sticks with T = -1 N/m",
                 near(r.T, -1) && r.slip == 0 && r.Tmax == 5);
  r = TangentialSpring::update(0, 0, 100, 0.1, 5, false);
  log.check_true("moved 0.1 m it slips: T = -5 N/m, slip 0.05 m",
                 near(r.T, -5) && near(r.slip, 0.05));
  r = TangentialSpring::update(-5, 100, 100, -0.02, 5, false);
  log.check_true("reversed by 0.02 m it unloads elastically to T = -3 N/m",
                 near(r.T, -3) && r.slip == 0);
  r = TangentialSpring::update(2, 100, 200, 0, 5, false);
  log.check_true("a doubled stiffness doubles T at the same displacement",
                 near(r.T, 4) && r.slip == 0);
  r = TangentialSpring::update(0, 0, 100, 0.1, 1, true);
  log.check_true("held, it has no cap: T = -10 N/m, no slip",
                 near(r.T, -10) && r.slip == 0 && near(r.Tmax, 10));
  log.check_true("impact law: unloading to half the largest overlap, B = 2, "
                 "scales by 0.5",
                 near(fdem::impact_unloading_factor(0.5, 1, 2), 0.5));
  log.check_true("impact law: B = 1 is elastic",
                 fdem::impact_unloading_factor(0.5, 1, 1) == 1);
  log.check_true("impact law: loading beyond the largest overlap is elastic",
                 fdem::impact_unloading_factor(1.2, 1, 3) == 1);

  // The law built from a scene's parameters, as the kernel asks it.
  fdem::ContactLawParameters lp{};
  lp.penalty_factor     = 2;
  lp.friction_angle     = 30;
  lp.unloading_exponent = 7;
  lp.tangential_ratio   = 0.5;
  const auto law        = fdem::ContactLaw::from(lp, 1e9, 4e9);
  log.check_true("law: the penalty scales with the stiffer owner (8e9 Pa)",
                 near(law.penalty, 8e9));
  log.check_true("law: the Coulomb cap at N = 3 N/m is tan 30 deg N",
                 near(law.tangential_cap(3), 3 * std::tan(M_PI / 6)));
  log.check_true("law: the stick stiffness of L = 1 m, h = 0.5 m is "
                 "0.5 x 3 p L / h = 2.4e10 N/m^2",
                 near(law.stick_stiffness(1, 0.5), 2.4e10));
  log.check_true("law: its unloading factor is the impact law's with B = 7",
                 near(law.normal_factor(0.5, 1), std::pow(0.5, 6)));
}
