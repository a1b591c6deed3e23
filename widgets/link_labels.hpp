#pragma once
// Short labels for inputs and networks as the paper writes them (φb, φk,st′ for the rate φ̇k,st, DS,
// ...) and the 3D walker's lateral states (θb roll, ψb yaw, φad hip adduction), for the matrix
// headers and the network diagram; unknown names come back readable.
#include <QString>

namespace walklab::widgets {

/// "stance_knee_angle" → "φk,st", "stance_knee_rate" → "φk,st′"; an unknown name with its
/// underscores as spaces.
QString input_symbol(const std::string& input_name);
/// "stance_knee" → "stance knee".
QString readable_name(const std::string& name);

}  // namespace walklab::widgets
