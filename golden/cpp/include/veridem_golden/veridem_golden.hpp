// veridem_golden: read veridem's golden datasets and candidate files and
// check a candidate against them (docs/golden-format.md).
#pragma once

#include "veridem_golden/candidate.hpp"
#include "veridem_golden/check.hpp"
#include "veridem_golden/golden.hpp"
#include "veridem_golden/report.hpp"
