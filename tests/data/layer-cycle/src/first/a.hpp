#pragma once
#include "second/b.hpp"
