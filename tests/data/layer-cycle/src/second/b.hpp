#pragma once
#include "first/a.hpp"
