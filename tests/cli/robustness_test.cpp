// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "cli_support.h"
