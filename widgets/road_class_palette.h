#pragma once
// One colour per ISO 8608 road class (section 3.5.1, Table 3.1), from green (A, very good)
// through yellow to dark red (H, very poor), and grey for a window of unknown class. The
// road PSD view, the road-class strip under the plots and the curve map draw with it.

#include "ridescope/engine/road/road_class.h"

#include <QColor>

#include <array>
#include <cstddef>

namespace ridescope {

inline QColor roadClassColour(std::size_t class_index) {
  static const std::array<QColor, road::kRoadClassCount> kColours = {
      QColor(26, 152, 80),   // A
      QColor(102, 189, 99),  // B
      QColor(166, 217, 106), // C
      QColor(238, 210, 80),  // D
      QColor(253, 174, 97),  // E
      QColor(244, 109, 67),  // F
      QColor(215, 48, 39),   // G
      QColor(140, 20, 60),   // H
  };
  return class_index < kColours.size() ? kColours[class_index] : QColor(175, 175, 175);
}
inline QColor roadClassColour(road::RoadClass c) { return roadClassColour(road::index(c)); }
inline QColor unknownRoadClassColour() { return QColor(175, 175, 175); }

}  // namespace ridescope
