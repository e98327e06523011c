#include <deal.II/base/data_out_base.h>

#include <fdem/base/errors.h>
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/io/fragment_logs.h>
#include <fdem/io/snapshot_writer.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace fdem
{
  FragmentLog::FragmentLog(const std::string &file, const bool append)
      : out(file, append)
  {
    if (!append)
      out.write("time,step,fragments,largest_mass,median_mass,smallest_mass,"
                "n_above_50pct,n_10_to_50pct,n_1_to_10pct,n_below_1pct\n");
  }

  void
  FragmentLog::write(const double                            time,
                     const unsigned long                     step,
                     const std::vector<Fragments::Fragment> &fragments,
                     const std::vector<double>              &body_mass)
  {
    std::vector<double> m;
    unsigned int        classes[4] = {0, 0, 0, 0};
    for (const auto &f : fragments)
      {
        m.push_back(f.mass);
        const double share = f.mass / body_mass[f.body];
        ++classes[share > 0.5 ? 0 : share > 0.1 ? 1 : share > 0.01 ? 2 : 3];
      }
    std::sort(m.begin(), m.end());
    const double largest  = m.empty() ? 0 : m.back();
    const double smallest = m.empty() ? 0 : m.front();
    const double median =
      m.empty() ?
        0 :
        (m.size() % 2 ? m[m.size() / 2] :
                        0.5 * (m[m.size() / 2 - 1] + m[m.size() / 2]));
    char buf[256];
    std::snprintf(buf,
                  sizeof(buf),
                  "%.9g,%lu,%zu,%.9g,%.9g,%.9g,%u,%u,%u,%u\n",
                  time,
                  step,
                  fragments.size(),
                  largest,
                  median,
                  smallest,
                  classes[0],
                  classes[1],
                  classes[2],
                  classes[3]);
    out.write(buf);
  }

  TrajectoryLog::TrajectoryLog(const std::string &file, const bool append)
      : out(file, append)
  {
    if (!append)
      out.write("time,fragment,mass,cx,cy,vx,vy,omega,kinetic,parent\n");
  }

  void
  TrajectoryLog::write(const double                            time,
                       const std::vector<Fragments::Fragment> &fragments,
                       const std::vector<bool>                &body_fracturable)
  {
    std::string rows;
    char        buf[256];
    for (unsigned int k = 0; k < fragments.size(); ++k)
      {
        const auto &f = fragments[k];
        if (!body_fracturable[f.body])
          continue;
        std::snprintf(buf,
                      sizeof(buf),
                      "%.6f,%u,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%u\n",
                      time,
                      k,
                      f.mass,
                      f.x,
                      f.y,
                      f.vx,
                      f.vy,
                      f.omega,
                      f.kinetic,
                      f.parent);
        rows += buf;
      }
    if (!rows.empty())
      out.write(rows);
  }

} // namespace fdem
