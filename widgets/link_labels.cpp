#include "widgets/link_labels.hpp"

#include <map>
#include <string>

namespace walklab::widgets {

QString input_symbol(const std::string& name) {
  // Rates carry a prime: the paper's combining dot (φ̇) does not render in every font.
  static const std::map<std::string, QString> symbols = {
      {"body_angle", QStringLiteral("φb")},
      {"stance_thigh_angle", QStringLiteral("φt,st")},
      {"inter_leg_angle", QStringLiteral("φil")},
      {"stance_knee_angle", QStringLiteral("φk,st")},
      {"swing_knee_angle", QStringLiteral("φk,sw")},
      {"stance_ankle_angle", QStringLiteral("φa,st")},
      {"swing_ankle_angle", QStringLiteral("φa,sw")},
      {"body_rate", QStringLiteral("φb′")},
      {"stance_thigh_rate", QStringLiteral("φt,st′")},
      {"inter_leg_rate", QStringLiteral("φil′")},
      {"stance_knee_rate", QStringLiteral("φk,st′")},
      {"swing_knee_rate", QStringLiteral("φk,sw′")},
      {"stance_ankle_rate", QStringLiteral("φa,st′")},
      {"swing_ankle_rate", QStringLiteral("φa,sw′")},
      {"double_stance", QStringLiteral("DS")},
      // The 3D walker's lateral states: roll θ, yaw ψ and hip adduction φad.
      {"body_roll_angle", QStringLiteral("θb")},
      {"body_yaw_angle", QStringLiteral("ψb")},
      {"hip_adduction_angle", QStringLiteral("φad")},
      {"stance_ankle_roll_angle", QStringLiteral("θa,st")},
      {"swing_ankle_roll_angle", QStringLiteral("θa,sw")},
      {"body_roll_rate", QStringLiteral("θb′")},
      {"body_yaw_rate", QStringLiteral("ψb′")},
      {"hip_adduction_rate", QStringLiteral("φad′")},
      {"stance_ankle_roll_rate", QStringLiteral("θa,st′")},
      {"swing_ankle_roll_rate", QStringLiteral("θa,sw′")},
      {"bias", QStringLiteral("bias")}};
  if (const auto it = symbols.find(name); it != symbols.end()) return it->second;
  return readable_name(name);
}

QString readable_name(const std::string& name) {
  return QString::fromStdString(name).replace(QLatin1Char('_'), QLatin1Char(' '));
}

}  // namespace walklab::widgets
