#include "importers/fleet_store_groups.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cctype>
#include <charconv>

namespace ridescope::fleet_store_detail {
namespace {

// A class, variable or component name of the store: letters, digits and '_' only, so that a
// space ends it in encodeAggregates' text and it reads the same in every database.
bool plainName(const std::string& name) {
  return !name.empty() && name.size() <= 64 &&
         std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

}  // namespace

QString edgesText(const std::vector<double>& edges) {
  QJsonArray a;
  for (double e : edges) a.append(e);
  return QString::fromUtf8(QJsonDocument(a).toJson(QJsonDocument::Compact));
}

std::vector<double> edgesOf(const QString& text) {
  std::vector<double> out;
  for (const QJsonValue& v : QJsonDocument::fromJson(text.toUtf8()).array()) out.push_back(v.toDouble());
  return out;
}

LayoutCheck checkAgainstLayout(const FleetProfile& profile, const FleetLayout& layout) {
  auto refuseName = [](const char* key, const std::string& name) {
    if (!plainName(name)) throw FleetProfileRefused(std::string(key) + " '" + name + "': a name of letters, digits and '_' is needed");
  };
  for (const auto& [name, mm] : profile.class_distance_mm) refuseName("roughness.distance_m", name);
  for (const auto& [name, l] : profile.time_at_level) refuseName("time_at_level", name);
  for (const auto& [name, rf] : profile.rainflow) refuseName("loads.rainflow", name);
  // The histograms and matrices must add up with the store's: the same edges and bins.
  LayoutCheck out{layout, {}};
  FleetLayout& fixed = out.layout;
  for (const auto& [name, levels] : profile.time_at_level) {
    const auto known = fixed.level_edges.find(name);
    if (levels.edges.size() != levels.seconds_us.size() + 1) {
      throw FleetProfileRefused("time_at_level." + name + ": " + std::to_string(levels.seconds_us.size()) + " bins for " +
                                std::to_string(levels.edges.size()) + " edges");
    }
    if (known == fixed.level_edges.end()) {
      fixed.level_edges[name] = levels.edges;
      out.new_meta.emplace_back(QStringLiteral("levels.") + QString::fromStdString(name), edgesText(levels.edges));
    } else if (known->second != levels.edges) {
      throw FleetProfileRefused("time_at_level." + name + ": the edges differ from the store's " +
                                edgesText(known->second).toStdString());
    }
  }
  for (const auto& [name, rf] : profile.rainflow) {
    const auto known = fixed.rainflow.find(name);
    if (known == fixed.rainflow.end()) {
      fixed.rainflow[name] = {rf.bins, rf.lower_N, rf.upper_N};
      const QJsonObject o{{QStringLiteral("bins"), rf.bins}, {QStringLiteral("lower_N"), rf.lower_N},
                          {QStringLiteral("upper_N"), rf.upper_N}};
      out.new_meta.emplace_back(QStringLiteral("rainflow.") + QString::fromStdString(name),
                                QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)));
    } else if (known->second.bins != rf.bins || known->second.lower_N != rf.lower_N ||
               known->second.upper_N != rf.upper_N) {
      throw FleetProfileRefused("loads.rainflow." + name + ": the bins differ from the store's (" +
                                std::to_string(known->second.bins) + " bins from " +
                                std::to_string(known->second.lower_N) + " to " +
                                std::to_string(known->second.upper_N) + " N)");
    }
    for (const FleetProfile::Rainflow::Cell& c : rf.cells) {
      if (c.from < 0 || c.to < 0 || c.from >= rf.bins || c.to >= rf.bins) {
        throw FleetProfileRefused("loads.rainflow." + name + ": the cell " + std::to_string(c.from) + ", " + std::to_string(c.to) +
                                  " lies outside its " + std::to_string(rf.bins) + " bins");
      }
    }
  }
  return out;
}

void GroupSums::clear() {
  profiles = 0;
  classes.clear();
  for (auto& [name, bins] : levels) std::fill(bins.begin(), bins.end(), 0);
  for (auto& [name, cells] : rainflow) cells.clear();
  aggregates.clear();
}

void GroupSums::add(const FleetProfile& p, const FleetLayout& layout) {
  ++profiles;
  for (const auto& [name, mm] : p.class_distance_mm) classes[name] += mm;
  for (const auto& [name, l] : p.time_at_level) {
    auto& bins = levels[name];
    if (bins.size() < l.seconds_us.size()) bins.resize(l.seconds_us.size(), 0);
    for (std::size_t b = 0; b < l.seconds_us.size(); ++b) bins[b] += l.seconds_us[b];
  }
  for (const auto& [name, rf] : p.rainflow) {
    const int n = layout.rainflow.at(name).bins;
    auto& cells = rainflow[name];
    for (const FleetProfile::Rainflow::Cell& c : rf.cells) {
      if (c.from >= 0 && c.to >= 0 && c.from < n && c.to < n) cells.push_back({c.from * n + c.to, c.half_cycles});
    }
  }
}

void GroupSums::merge() {
  for (auto& [name, cells] : rainflow) {
    std::sort(cells.begin(), cells.end(), [](const RainflowCellSum& a, const RainflowCellSum& b) { return a.cell < b.cell; });
    std::size_t kept = 0;
    for (std::size_t i = 0; i < cells.size();) {
      RainflowCellSum sum = cells[i];
      for (++i; i < cells.size() && cells[i].cell == sum.cell; ++i) sum.half_cycles += cells[i].half_cycles;
      if (sum.half_cycles != 0) cells[kept++] = sum;
    }
    cells.resize(kept);
  }
}

void appendNumber(std::string& out, std::int64_t v) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  out.append(buffer, end);
}

std::string encodeAggregates(const FleetProfile& p) {
  std::string out;
  for (const auto& [name, mm] : p.class_distance_mm) {
    out += "c " + name + ' ';
    appendNumber(out, mm);
    out += '\n';
  }
  for (const auto& [name, l] : p.time_at_level) {
    out += "l " + name;
    for (std::size_t b = 0; b < l.seconds_us.size(); ++b) {
      if (l.seconds_us[b] == 0) continue;
      out += ' ';
      appendNumber(out, static_cast<std::int64_t>(b));
      out += ':';
      appendNumber(out, l.seconds_us[b]);
    }
    out += '\n';
  }
  for (const auto& [name, rf] : p.rainflow) {
    out += "r " + name;
    for (const FleetProfile::Rainflow::Cell& c : rf.cells) {
      out += ' ';
      appendNumber(out, c.from);
      out += ':';
      appendNumber(out, c.to);
      out += ':';
      appendNumber(out, c.half_cycles);
    }
    out += '\n';
  }
  return out;
}

bool decodeAggregates(const std::string& text, const FleetLayout& layout, FleetProfile& p) {
  std::size_t pos = 0;
  auto number = [&](std::int64_t& v) {
    const auto r = std::from_chars(text.data() + pos, text.data() + text.size(), v);
    if (r.ec != std::errc()) return false;
    pos = static_cast<std::size_t>(r.ptr - text.data());
    return true;
  };
  auto expect = [&](char c) {
    if (pos >= text.size() || text[pos] != c) return false;
    ++pos;
    return true;
  };
  while (pos < text.size()) {
    const char kind = text[pos++];
    if (!expect(' ')) return false;
    const std::size_t end = text.find_first_of(" \n", pos);
    if (end == std::string::npos) return false;
    const std::string name = text.substr(pos, end - pos);
    pos = end;
    if (kind == 'c') {
      std::int64_t mm = 0;
      if (!expect(' ') || !number(mm)) return false;
      p.class_distance_mm[name] = mm;
    } else if (kind == 'l') {
      const auto edges = layout.level_edges.find(name);
      if (edges == layout.level_edges.end() || edges->second.empty()) return false;
      FleetProfile::Levels& l = p.time_at_level[name];
      l.edges = edges->second;
      l.seconds_us.assign(edges->second.size() - 1, 0);
      while (pos < text.size() && text[pos] == ' ') {
        ++pos;
        std::int64_t bin = 0, us = 0;
        if (!number(bin) || !expect(':') || !number(us) || bin < 0 || static_cast<std::size_t>(bin) >= l.seconds_us.size()) return false;
        l.seconds_us[static_cast<std::size_t>(bin)] = us;
      }
    } else if (kind == 'r') {
      const auto bins = layout.rainflow.find(name);
      if (bins == layout.rainflow.end()) return false;
      FleetProfile::Rainflow& rf = p.rainflow[name];
      rf.bins = bins->second.bins;
      rf.lower_N = bins->second.lower_N;
      rf.upper_N = bins->second.upper_N;
      while (pos < text.size() && text[pos] == ' ') {
        ++pos;
        std::int64_t from = 0, to = 0, n = 0;
        if (!number(from) || !expect(':') || !number(to) || !expect(':') || !number(n)) return false;
        rf.cells.push_back({static_cast<int>(from), static_cast<int>(to), n});
      }
    } else {
      return false;
    }
    if (!expect('\n')) return false;
  }
  return true;
}

}  // namespace ridescope::fleet_store_detail
