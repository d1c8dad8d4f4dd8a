// One genetic element: type, sign and a point in the abstract 2-D space of chemical
// interactions (docs/model.md section 1). Unrelated to physical space.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace animat {

enum class ElementType : std::uint8_t {
  kPromoter,   // P: regulatory site of the unit that follows
  kTf,         // T: gene coding a transcription factor (max concentration grn.tf_max)
  kDiffusive,  // D: gene coding a product that diffuses between cells (max grn.diffusive_max)
  kInput,      // I: special element, carries an environmental signal
  kOutput,     // O: special element, a regulatory site read as a cell action
};

// Fixed roles of the five inputs [paper].
enum class InputRole : std::uint8_t { kMorphogen0, kMorphogen1, kMorphogen2, kBias, kFood };
// Fixed roles of the five outputs [paper].
enum class OutputRole : std::uint8_t {
  kDivision,
  kRotateLeft,
  kRotateRight,
  kContraction,
  kExpansion
};

inline constexpr int kNumInputs = 5;
inline constexpr int kNumOutputs = 5;
inline constexpr int kNumCoords = 2;

struct Element {
  ElementType type = ElementType::kPromoter;
  std::int8_t sign = 1;  // +1 or -1
  // Which input or output this special element stands for; 0 for P, T and D.
  std::uint8_t role = 0;
  std::array<double, kNumCoords> coords{};

  bool operator==(const Element&) const = default;
};

constexpr bool is_gene(ElementType t) {
  return t == ElementType::kTf || t == ElementType::kDiffusive;
}
constexpr bool is_special(ElementType t) {
  return t == ElementType::kInput || t == ElementType::kOutput;
}
// Elements whose concentration regulates others: genes' products and inputs.
constexpr bool is_carrier(ElementType t) {
  return is_gene(t) || t == ElementType::kInput;
}
// Elements that are regulated: promoters and outputs.
constexpr bool is_site(ElementType t) {
  return t == ElementType::kPromoter || t == ElementType::kOutput;
}

// One-letter names used in genome files and printouts: P T D I O.
char type_letter(ElementType t);
std::optional<ElementType> type_from_letter(std::string_view s);

std::string_view input_role_name(int role);  // morphogen0 .. morphogen2, bias, food
std::string_view output_role_name(
    int role);  // division, rotate_left, rotate_right, contraction, expansion
std::optional<int> input_role_from_name(std::string_view s);
std::optional<int> output_role_from_name(std::string_view s);

}  // namespace animat
