#pragma once
// A workspace (project) file, `.rsw`: the rides a person had open and how, so that the
// window comes back as it was. Versioned JSON (docs/workspaces.md):
//   {"format": "ridescope-workspace", "version": 1,
//    "rides": [{"path": "rides/a.csv", "sha256": "3f…", "dbc": "bus.dbc",
//               "gps": {"path": "gps/a.gpx", "offset_s": 12.5},      // or "offset_s": "absolute"
//               "channel_map": "bench logger 7",
//               "time_offset_s": 0, "distance_offset_m": 0},
//              {"path": "scenarios/pass.json", "sha256": "9b…",      // a simulated ride (version 2):
//               "simulation": {"vehicle": {"preset": "reference"}, "seed": 7}},   // its scenario file
//              {"estimated": {"from": 1, "vehicle": {"preset": "reference"}}}],   // an estimated ride (2)
//    "layout": {…PlotLayout JSON (widgets/plot_layout.h)…, each plot with "rides": [0, 1]},
//    "window": {"state": "<base64>", "geometry": "<base64>"},
//    "labels": "labels.json", "vehicle": {"preset": "reference"} | {"file": "bike.json"},
//    "impact_model": "model.json",
//    "not_saved": ["sample (estimated): …"]}   // the open rides the file cannot bring back
// Every path is written relative to the workspace file's folder where it can be and read
// back as an absolute path. Only "format", "version" and "rides" are required.
//
// The functions here are pure: text in, a Workspace out, or an ImportError naming the file
// and the key at fault ("work.rsw: rides[1].gps.offset_s: expected a number").

#include "importers/file_hash.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <cstdint>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope {

struct WorkspaceGps {
  QString path;                    // absolute
  std::optional<double> offset_s;  // nullopt: both clocks absolute ("absolute")
  bool operator==(const WorkspaceGps&) const = default;
};

struct WorkspaceVehicle {
  enum class Kind { Preset, File };
  Kind kind = Kind::Preset;
  QString name;  // the preset's name, or the file's absolute path
  bool operator==(const WorkspaceVehicle&) const = default;
};

// A simulated ride: the simulator is deterministic given the scenario, the vehicle and the
// seed, so these (and the scenario file, the ride's path) rebuild it bit for bit.
struct WorkspaceSimulation {
  WorkspaceVehicle vehicle;  // the scenario's vehicle as simulated
  std::uint64_t seed = 1;    // 0 … 2^53, as a scenario file holds it
  bool operator==(const WorkspaceSimulation&) const = default;
};

// An estimated ride (Ride → Estimate customer loads): the analysis of an earlier ride of the
// workspace with a vehicle, run again to rebuild it.
struct WorkspaceEstimate {
  int from = 0;              // the index in Workspace::rides of the ride estimated (< its own)
  WorkspaceVehicle vehicle;  // the vehicle the analysis ran with
  bool operator==(const WorkspaceEstimate&) const = default;
};

struct WorkspaceRide {
  // An estimated ride has no path, sha256, dbc, gps or channel map of its own.
  std::optional<WorkspaceEstimate> estimate;
  QString path;    // absolute; of a simulated ride its scenario file
  QString sha256;  // lower-case hex of the bytes the ride (or its scenario) was opened from
  std::optional<WorkspaceSimulation> simulation;  // set: simulated from the scenario `path`
  QString dbc;     // the DBC that decoded a CAN log; empty: none
  std::optional<WorkspaceGps> gps;
  QString channel_map;  // the logger whose saved channel map was applied; empty: none
  // Where the ride is drawn when rides are compared: shifted by these along the x-axis.
  double time_offset_s = 0.0;
  double distance_offset_m = 0.0;
  bool operator==(const WorkspaceRide&) const = default;
};

struct Workspace {
  std::vector<WorkspaceRide> rides;
  // The plots as PlotLayout's JSON (read by widgets/plot_layout.h); empty: none saved.
  QJsonObject layout;
  // For each plot of `layout`, the index into `rides` of each of its channels.
  std::vector<std::vector<int>> layout_rides;
  QByteArray window_state;     // QMainWindow::saveState
  QByteArray window_geometry;  // QWidget::saveGeometry
  QString labels;              // the labels file; empty: none
  std::optional<WorkspaceVehicle> vehicle;
  QString impact_model;  // empty: the bundled model
  // The open rides the workspace cannot bring back (an estimated ride, a ride simulated
  // from a scenario that is in no file), each as a sentence naming it; written for a person
  // reading the file, not read back as rides.
  QStringList not_saved;
  bool operator==(const Workspace&) const = default;
};

// The format tag and the newest version read. Version 2 added simulated and estimated
// rides; a workspace without one is written as version 1, which older readers read as well.
QString workspaceFormat();
int workspaceVersion();
int workspaceVersionFor(const Workspace& workspace);  // the version written

// `file_path`: where the workspace is (to be) saved; paths are written relative to its folder.
QByteArray workspaceJson(const Workspace& workspace, const QString& file_path);
// `file_path` names the file in errors and resolves the relative paths. Throws ImportError.
Workspace parseWorkspace(std::string_view text, const QString& file_path);

Workspace loadWorkspaceFile(const QString& path);               // throws ImportError
void saveWorkspaceFile(const QString& path, const Workspace& w);  // atomic; throws WriteError

}  // namespace ridescope
