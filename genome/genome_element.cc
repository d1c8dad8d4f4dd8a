#include "genome/genome_element.h"

namespace animat {
namespace {

constexpr std::array<std::string_view, kNumInputs> kInputNames = {"morphogen0", "morphogen1",
                                                                  "morphogen2", "bias", "food"};
constexpr std::array<std::string_view, kNumOutputs> kOutputNames = {
    "division", "rotate_left", "rotate_right", "contraction", "expansion"};

template <std::size_t N>
std::optional<int> find_name(const std::array<std::string_view, N>& names, std::string_view s) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == s) return static_cast<int>(i);
  return std::nullopt;
}

}  // namespace

char type_letter(ElementType t) {
  switch (t) {
    case ElementType::kPromoter:
      return 'P';
    case ElementType::kTf:
      return 'T';
    case ElementType::kDiffusive:
      return 'D';
    case ElementType::kInput:
      return 'I';
    case ElementType::kOutput:
      return 'O';
  }
  return '?';
}

std::optional<ElementType> type_from_letter(std::string_view s) {
  if (s == "P") return ElementType::kPromoter;
  if (s == "T") return ElementType::kTf;
  if (s == "D") return ElementType::kDiffusive;
  if (s == "I") return ElementType::kInput;
  if (s == "O") return ElementType::kOutput;
  return std::nullopt;
}

std::string_view input_role_name(int role) {
  return role >= 0 && role < kNumInputs ? kInputNames[role] : std::string_view("?");
}
std::string_view output_role_name(int role) {
  return role >= 0 && role < kNumOutputs ? kOutputNames[role] : std::string_view("?");
}
std::optional<int> input_role_from_name(std::string_view s) {
  return find_name(kInputNames, s);
}
std::optional<int> output_role_from_name(std::string_view s) {
  return find_name(kOutputNames, s);
}

}  // namespace animat
