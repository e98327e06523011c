// The entry readers and patterns that the subsections of the scene file
// share (scene/parameters*.cc): pairs of numbers, lists of names and of
// points, the 'Ground motion x' and 'Ground motion y' subsections.
#ifndef fdem_scene_parameter_entries_h
#define fdem_scene_parameter_entries_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fdem/base/errors.h>
#include <fdem/scene/parameters.h>

#include <array>
#include <string>
#include <vector>

namespace fdem
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  inline std::array<double, 2>
  get_pair(ParameterHandler &prm, const std::string &entry)
  {
    const auto v = dealii::Utilities::string_to_double(
      dealii::Utilities::split_string_list(prm.get(entry)));
    return {{v[0], v[1]}};
  }

  inline std::vector<std::string>
  get_names(ParameterHandler &prm, const std::string &entry)
  {
    return split_names(prm.get(entry));
  }

  const dealii::Patterns::List two_doubles(Double(), 2, 2);

  // A selection entry and the enum it reads into, from one table of
  // (name, value): the pattern is made from the table and the value read
  // through it, so that a new choice is one row (no pattern string and
  // parse chain to keep in step with the enum).
  template <typename E>
  struct Choice
  {
    const char *name;
    E           value;
  };

  template <typename E, std::size_t N>
  Selection
  selection_of(const Choice<E> (&table)[N])
  {
    std::string names;
    for (const auto &c : table)
      names += (names.empty() ? "" : "|") + std::string(c.name);
    return Selection(names);
  }

  // The value of a selection entry declared with selection_of(table).
  template <typename E, std::size_t N>
  E
  get_choice(ParameterHandler  &prm,
             const std::string &entry,
             const Choice<E> (&table)[N])
  {
    const std::string v = prm.get(entry);
    for (const auto &c : table)
      if (v == c.name)
        return c.value;
    throw InputError("'" + entry + "' = '" + v + "' is not one of its choices");
  }

  // "x, y; x, y; ...": any number of points.
  const dealii::Patterns::List
    point_list(dealii::Patterns::List(Double(), 2, 2, ","),
               0,
               dealii::Patterns::List::max_int_value,
               ";");

  inline std::vector<std::array<double, 2>>
  get_points(ParameterHandler &prm, const std::string &entry)
  {
    std::vector<std::array<double, 2>> points;
    for (const auto &p :
         dealii::Utilities::split_string_list(prm.get(entry), ';'))
      if (!p.empty())
        {
          const auto v = dealii::Utilities::string_to_double(
            dealii::Utilities::split_string_list(p, ','));
          points.push_back({{v[0], v[1]}});
        }
    return points;
  }

  // Subsections 'Ground motion x' and 'Ground motion y'.
  inline void
  declare_ground_motion(ParameterHandler &prm)
  {
    for (const char *c : {"x", "y"})
      {
        prm.enter_subsection(std::string("Ground motion ") + c);
        TimeHistoryParameters::declare(prm);
        prm.leave_subsection();
      }
  }

  inline void
  parse_ground_motion(ParameterHandler                     &prm,
                      std::array<TimeHistoryParameters, 2> &motion)
  {
    for (unsigned int d = 0; d < 2; ++d)
      {
        prm.enter_subsection(std::string("Ground motion ") + "xy"[d]);
        motion[d].parse(prm);
        prm.leave_subsection();
      }
  }
} // namespace fdem

#endif
