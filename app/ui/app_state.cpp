// PLACEHOLDER owned by the app helper.
#include "app_state.h"
