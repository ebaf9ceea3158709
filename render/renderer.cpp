// PLACEHOLDER owned by the app helper.
