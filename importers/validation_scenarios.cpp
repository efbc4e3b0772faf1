#include "importers/validation_scenarios.h"

#include "importers/resources.h"
#include "importers/scenario_file.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <array>
#include <optional>
#include <utility>

namespace ridescope {
namespace {

constexpr std::array<std::pair<const char*, validation::LoadsCheck>, 4> kChecks{{
    {"slope_plateaus", validation::LoadsCheck::kPlateaus},
    {"elevation", validation::LoadsCheck::kElevation},
    {"mass", validation::LoadsCheck::kMass},
    {"pseudo_damage", validation::LoadsCheck::kDamage},
}};

// The file's `validation` key; nullopt without one.
std::optional<QString> validationKey(const std::string& path) {
  QFile file(QFile::decodeName(QByteArray::fromStdString(path)));
  if (!file.open(QIODevice::ReadOnly)) throw ImportError(path, "cannot open: " + file.errorString().toStdString());
  const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();  // loadScenario reports bad JSON
  const QJsonValue value = root.value(QStringLiteral("validation"));
  if (value.isUndefined()) return std::nullopt;
  if (!value.isString()) throw ImportError(path, "key 'validation': expected a string");
  return value.toString();
}

// The file's `validation` key: nullopt for a check that is not one of the loads checks.
std::optional<validation::LoadsCheck> checkOf(const std::string& path) {
  const std::optional<QString> key = validationKey(path);
  if (!key) return std::nullopt;
  for (const auto& [name, check] : kChecks) {
    if (*key == QLatin1String(name)) return check;
  }
  return std::nullopt;
}

}  // namespace

std::string validationScenarioDirectory() { return resourceDirectory("validation"); }

validation::LoadsScenario loadLoadsValidationScenario(const std::string& path) {
  sim::Scenario scenario = loadScenario(path);
  const std::optional<validation::LoadsCheck> check = checkOf(path);
  if (!check) {
    throw ImportError(path, "key 'validation': expected one of slope_plateaus, elevation, mass, pseudo_damage");
  }
  return {*check, std::move(scenario)};
}

std::vector<validation::LoadsScenario> loadLoadsValidationScenarios(const std::string& directory) {
  const std::string dir = directory.empty() ? validationScenarioDirectory() : directory;
  const QDir folder(QFile::decodeName(QByteArray::fromStdString(dir)));
  std::vector<validation::LoadsScenario> out;
  for (const QString& name : folder.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
    const std::string path = QFile::encodeName(folder.filePath(name)).toStdString();
    const std::optional<validation::LoadsCheck> check = checkOf(path);
    if (check) out.push_back({*check, loadScenario(path)});
  }
  if (out.empty()) throw ImportError(dir, "no validation rides of the loads found");
  return out;
}

std::vector<sim::Scenario> loadValidationScenarios(const std::string& check, const std::string& directory) {
  const std::string dir = directory.empty() ? validationScenarioDirectory() : directory;
  const QDir folder(QFile::decodeName(QByteArray::fromStdString(dir)));
  std::vector<sim::Scenario> out;
  for (const QString& name : folder.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
    const std::string path = QFile::encodeName(folder.filePath(name)).toStdString();
    if (validationKey(path) == QString::fromStdString(check)) out.push_back(loadScenario(path));
  }
  if (out.empty()) throw ImportError(dir, "no validation rides '" + check + "' found");
  return out;
}

}  // namespace ridescope
