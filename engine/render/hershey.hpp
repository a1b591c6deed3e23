#pragma once
// OpenCV's Hershey fonts draw ASCII alone: every other byte of a UTF-8 string comes out as '?',
// so that the overlay's "walking · a push to come" read "walking ?? a push to come", on the
// desktop and in recorded videos. Text for the images goes through hershey_text first.
#include <string>
#include <string_view>

namespace walklab::render {

/// `utf8` in the characters a Hershey font has: ASCII as it is; the punctuation, Greek letters
/// and accented Latin letters WalkLab's text and names use spelt in ASCII ("·" as "-", "φ" as
/// "phi", "′" as "'", "é" as "e"); any other character, or a byte that is not UTF-8, one '?'.
std::string hershey_text(std::string_view utf8);

}  // namespace walklab::render
