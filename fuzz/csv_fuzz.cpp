// libFuzzer target for the strict CSV reader: any byte string must either parse or throw
// InputError, never crash, hang or read out of bounds; a parsed table must be self-consistent.
// The first input byte picks one of three column layouts (forces, markers, leds-like).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "graspkit/analysis/csv.hpp"
#include "graspkit/models/error.hpp"

using namespace graspkit::analysis;

namespace {
CsvOptions Layout(std::uint8_t which) {
  CsvOptions o;
  switch (which % 3) {
    case 0:
      o.columns = {{"t_s", CsvKind::kNumber, CsvOrder::kStrictlyIncreasing}, {"index_N"}, {"thumb_N"}};
      o.rate_hz = 100;
      o.rate_column = "t_s";
      o.min_rows = 2;
      break;
    case 1:
      o.columns = {{"frame", CsvKind::kInteger, CsvOrder::kNonDecreasing}, {"t_s", CsvKind::kNumber, CsvOrder::kNonDecreasing},
                   {"marker", CsvKind::kText}, {"x_px"}, {"y_px"}, {"quality", CsvKind::kNumber, CsvOrder::kAny, false}};
      o.min_rows = 0;
      break;
    default:
      o.columns = {{"a", CsvKind::kText}, {"b", CsvKind::kInteger}, {"c", CsvKind::kNumber, CsvOrder::kAny, false}};
      o.min_rows = 0;
      o.max_columns = 8;
      o.max_text_bytes = 16;
      break;
  }
  return o;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const CsvOptions o = Layout(data[0]);
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const CsvTable t = ParseCsv(text, "fuzz.csv", o);
    for (std::size_t k = 0; k < o.columns.size(); ++k) {
      if (!t.present[k]) continue;
      const std::size_t n = o.columns[k].kind == CsvKind::kText ? t.texts[k].size() : t.numbers[k].size();
      if (n != t.rows) std::abort();  // every present column has one value per row
      if (o.columns[k].order == CsvOrder::kStrictlyIncreasing)
        for (std::size_t i = 1; i < n; ++i)
          if (!(t.numbers[k][i] > t.numbers[k][i - 1])) std::abort();
    }
  } catch (const graspkit::InputError&) {
  }
  return 0;
}
