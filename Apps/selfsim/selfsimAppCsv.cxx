// SPDX-License-Identifier: GPL-3.0-or-later
// The CSV rows of the command line's input tables (study points, labeling manifests).
#include "selfsimApp.h"

#include <sstream>

namespace selfsim
{
namespace app
{
namespace
{
std::string Trim(const std::string& text)
{
  const size_t first = text.find_first_not_of(" \t\r");
  const size_t last = text.find_last_not_of(" \t\r");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}
} // namespace

std::vector<CsvRow> ReadCsvRows(std::istream& in)
{
  std::vector<CsvRow> rows;
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    line = Trim(line);
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    CsvRow row;
    row.Line = number;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ','))
    {
      row.Fields.push_back(Trim(field));
    }
    rows.push_back(row);
  }
  return rows;
}
} // namespace app
} // namespace selfsim
