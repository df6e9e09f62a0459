// adhroll: the umbrella header.
#pragma once
#include "adhroll/asperity.hpp"
#include "adhroll/contact.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/error.hpp"
#include "adhroll/evaluation.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/material.hpp"
#include "adhroll/model.hpp"
#include "adhroll/model_concept.hpp"
#include "adhroll/si.hpp"
#include "adhroll/table.hpp"
#include "adhroll/version.hpp"
