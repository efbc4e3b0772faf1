#pragma once
// The fleet window (File → Open fleet…): a fleet.json and the vehicles of the store it
// names, as the vehicle table (id, grouping fields, features) and the three fleet views of
// widgets/fleet_views.h — the histogram of a chosen feature (Figure 5.3), the box plots of
// a chosen feature by a chosen grouping field (Figure 5.4) and the persona scatter on two
// chosen persona features.

#include "importers/fleet_summary.h"

#include <QDialog>
#include <QJsonObject>
#include <QMainWindow>

#include <vector>

class QComboBox;
class QLineEdit;
class QTableWidget;

namespace ridescope {

// File → Open fleet database…: a store's URL in the syntax of `ridescope fleet --db`
// (sqlite:PATH or postgresql://USER@HOST:PORT/DBNAME) and its password, not echoed.
class FleetDatabaseDialog : public QDialog {
  Q_OBJECT
 public:
  explicit FleetDatabaseDialog(QWidget* parent = nullptr);
  QLineEdit* urlEdit() const { return url_; }
  QLineEdit* passwordEdit() const { return password_; }
  // The URL with the password, if one is typed, as the URL's.
  QString url() const;

 private:
  QLineEdit* url_;
  QLineEdit* password_;
};

class FeatureHistogramView;
class GroupBoxView;
class PersonaScatterView;

class FleetWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit FleetWindow(QWidget* parent = nullptr);

  // Reads `fleet_json` and the vehicles of the SQLite store it names ("store"; a relative
  // path from the working folder, else fleet.sqlite beside the file). Returns an empty
  // string when shown, else a message naming the file.
  QString open(const QString& fleet_json);
  // The vehicles of every profile of the store at `url` (as `ridescope fleet --db` takes
  // it), opened read-only, with the fleet statistics computed here as `--all` would. Returns
  // an empty string when shown, else a message naming the URL without its password.
  QString openDatabase(const QString& url);
  // File → Open fleet database…: asks for the URL and opens it, warning of an error. true:
  // opened.
  bool askForDatabase();

  QTableWidget* vehicleTable() const { return table_; }
  // Shows only the table's rows with a cell that contains `text` (case-insensitive); empty:
  // every row.
  QLineEdit* tableFilter() const { return filter_; }
  void setTableFilter(const QString& text);

  // File → Export figure: the histogram ("quantiles"), the box plots ("groups") or the
  // persona scatter ("personas") as .png, .svg or .pdf. Returns an empty string when
  // written, else a message naming the path.
  QString exportView(const QString& view, const QString& path);
  QComboBox* featureChoice() const { return feature_; }
  QComboBox* fieldChoice() const { return field_; }
  QComboBox* boxFeatureChoice() const { return box_feature_; }
  QComboBox* personaXChoice() const { return persona_x_; }
  QComboBox* personaYChoice() const { return persona_y_; }
  FeatureHistogramView* histogram() const { return histogram_; }
  GroupBoxView* boxes() const { return boxes_; }
  PersonaScatterView* personas() const { return personas_; }

 private:
  void fill();

  QJsonObject fleet_;
  std::vector<VehicleFeatures> vehicles_;
  QTableWidget* table_;
  QLineEdit* filter_;
  QComboBox* feature_;
  QComboBox* field_;
  QComboBox* box_feature_;
  QComboBox* persona_x_;
  QComboBox* persona_y_;
  FeatureHistogramView* histogram_;
  GroupBoxView* boxes_;
  PersonaScatterView* personas_;
};

}  // namespace ridescope
