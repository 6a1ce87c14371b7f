#version 330 core
// depth only
void main() {}
