#ifndef fdem_scene_plausibility_h
#define fdem_scene_plausibility_h

namespace fdem
{
  struct Parameters;

  // Plausibility ranges of the physical entries, beyond what their
  // patterns allow (a pattern only bounds a value's sign): a density of
  // 1e308 kg/m^3 parses, and then gives NaN energies. Throws InputError
  // naming the subsection, the entry, its value and the range; the ranges
  // are in doc/robustness.md ("Refused at set-up").
  void
  check_plausible(const Parameters &p);
} // namespace fdem

#endif
