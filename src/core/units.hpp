#pragma once
// placeholder: written by the units/scenario work
