#pragma once
// The usage profile as `profile.json` (profile.md). Only the sections whose estimators exist
// are written; a section is absent rather than faked.

#include "ridescope/engine/analysis.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace ridescope {

inline constexpr const char* kProfileSchema = "ridescope.profile/1";

struct ProfileContext {
  QString software_version;
  QString vehicle_name;  // empty while no vehicle file took part in the analysis
  QString input_sha256;
  // The estimators' tuning the analysis used (tuningToJson, tuning_file.h); written as
  // software.tuning when not empty.
  QJsonObject tuning;
};

QJsonObject profileToJson(const AnalysisResult& result, const ProfileContext& context);
QByteArray profileJsonBytes(const AnalysisResult& result, const ProfileContext& context);

}  // namespace ridescope
