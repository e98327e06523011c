#ifndef fdem_discrete_cohesive_interfaces_h
#define fdem_discrete_cohesive_interfaces_h

#include <fdem/core/force_contributor.h>

#include <string>
#include <vector>

namespace fdem
{
  class Body;

  // The interior edges of fracturable bodies. Each edge joins two triangles
  // that have their own nodes; the two node pairs at its ends are held
  // together by a penalty on their separation, split into opening o and
  // sliding s in the edge's current frame (Munjiza 2004, ch. 8): traction
  // sigma = p_n o, tau = p_t s, integrated by the trapezoidal rule along the
  // reference edge length. With a large penalty the body behaves as one piece.
  class CohesiveInterfaces : public ForceContributor
  {
  public:
    // Adds every interior edge of a fracturable body; the penalty is
    // factor * E / h with h = (A1 + A2) / L the mean altitude of the two
    // triangles on the edge of length L.
    void
    add_body(const Body &body);

    std::string
    name() const override
    {
      return "cohesive interfaces";
    }

    void
    add_forces(NodalState &s, double dt) override;

    void
    energy(const NodalState &s, std::vector<EnergyTerm> &terms) const override;

    unsigned int
    n_interfaces() const
    {
      return length.size();
    }

  private:
    // Per interface: nodes a0, a1 on one side and b0, b1 on the other, with
    // a0 and b0 at the same reference point.
    std::vector<unsigned int> nodes;
    std::vector<double>       length;  // reference length [m]
    std::vector<double>       penalty; // [Pa/m]
  };
} // namespace fdem

#endif
