// PLACEHOLDER owned by the app helper: replace with the headless UI logic.
#pragma once
