// PLACEHOLDER owned by the app helper.
int main() { return 1; }
