#pragma once
// The fleet store's own pieces (fleet_store.cpp): a profile's aggregates checked against the
// store's layout, summed into a group, and kept as text to split a group again. Not for use
// outside the store.

#include "importers/fleet_store.h"

#include <QString>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ridescope::fleet_store_detail {

// The store's layout with what `profile` adds to it (a variable or component the store has
// not seen), and those additions as fleet_meta rows (key, value). Throws FleetProfileRefused
// for a name that is not plain (letters, digits, _), edges or bins that differ from the
// store's, or a cell outside its bins; naming the profile's key.
struct LayoutCheck {
  FleetLayout layout;
  std::vector<std::pair<QString, QString>> new_meta;
};
LayoutCheck checkAgainstLayout(const FleetProfile& profile, const FleetLayout& layout);

// A level's edges as fleet_meta keeps them (a JSON array), and back.
QString edgesText(const std::vector<double>& edges);
std::vector<double> edgesOf(const QString& text);

// `v` in decimal appended to `out`.
void appendNumber(std::string& out, std::int64_t v);

// The histograms and matrices of one group, summed (whole numbers: exact in any order).
struct GroupSums {
  std::int64_t group_id = 0;
  QString vehicle;
  std::int64_t vehicle_key = 0;
  int profiles = 0;
  std::map<std::string, std::int64_t> classes;
  std::map<std::string, std::vector<std::int64_t>> levels;  // per bin
  // By component, the profiles' cells as added; merged() sorts and sums them.
  std::map<std::string, std::vector<RainflowCellSum>> rainflow;
  // Each profile's number and encodeAggregates text, kept where the group has several.
  std::vector<std::pair<std::int64_t, std::string>> aggregates;

  // Empty again, keeping the buffers for the next group.
  void clear();
  // Adds a profile that checkAgainstLayout accepted for `layout`.
  void add(const FleetProfile& p, const FleetLayout& layout);
  // Each component's cells in ascending order, one sum a cell, no zeros.
  void merge();
};

// A profile's histograms and matrices as text, one line each: "c CLASS MM", "l VARIABLE
// BIN:US …" and "r COMPONENT FROM:TO:HALF_CYCLES …" (non-zero bins and cells; names are
// plain, so a space ends them).
std::string encodeAggregates(const FleetProfile& p);

// encodeAggregates read back into a profile's classes, levels and cells (the level's bins
// as many as the store's edges give). false: not such text.
bool decodeAggregates(const std::string& text, const FleetLayout& layout, FleetProfile& p);

}  // namespace ridescope::fleet_store_detail
