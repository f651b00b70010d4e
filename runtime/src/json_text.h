// Internal: the text of every JSON artefact (grasp.json, path.json, manifest.json,
// summary.json), canonical so that the same run reads the same everywhere.
//
// The layout is nlohmann::json's dump(2), but every floating-point number is the shortest
// decimal that parses back to the same double (nlohmann's Grisu2 sometimes prints 17 digits
// where 16 do), laid out as nlohmann lays numbers out: fixed notation with at least one decimal
// (`1.0`, `0.001`) where the decimal point is within 15 digits of the first, else `1e-05`.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace taskgrasp::runtime::detail {

/// A finite double's canonical JSON text; "null" for NaN and infinities, as nlohmann writes.
std::string json_number(double x);

/// `j` as dump(2) would write it, with json_number for floating-point values, plus a newline.
std::string json_text(const nlohmann::ordered_json& j);

/// manifest.json's text, sealed: its last key, `manifest_sha256`, is the SHA-256 of the text
/// with that value written as 64 zeros, so that an edit to the manifest itself is seen as an
/// edit to any other artefact is (its digest under `sha256`).
std::string sealed_manifest_text(nlohmann::ordered_json manifest);

/// Whether a manifest's text still holds its seal; nothing for a manifest without one (written
/// before seals, 2026-12-24).
std::optional<bool> manifest_seal_holds(std::string text);

}  // namespace taskgrasp::runtime::detail
