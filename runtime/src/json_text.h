// Internal: the text of every JSON artefact (grasp.json, path.json, manifest.json,
// summary.json), canonical so that the same run reads the same everywhere.
//
// The layout is nlohmann::json's dump(2), but every floating-point number is the shortest
// decimal that parses back to the same double (nlohmann's Grisu2 sometimes prints 17 digits
// where 16 do), laid out as nlohmann lays numbers out: fixed notation with at least one decimal
// (`1.0`, `0.001`) where the decimal point is within 15 digits of the first, else `1e-05`.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace taskgrasp::runtime::detail {

/// A finite double's canonical JSON text; "null" for NaN and infinities, as nlohmann writes.
std::string json_number(double x);

/// `j` as dump(2) would write it, with json_number for floating-point values, plus a newline.
std::string json_text(const nlohmann::ordered_json& j);

}  // namespace taskgrasp::runtime::detail
