#pragma once
// A GLSL program built from DIR/NAME.vert and DIR/NAME.frag, read at run time.
#include "Gl.h"

#include <glm/glm.hpp>
#include <string>
#include <unordered_map>

namespace explorer {

class ShaderProgram {
public:
    ShaderProgram() = default;
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    // Throws std::runtime_error with the compiler/linker log and the file name.
    void load(const std::string& dir, const std::string& name);
    void use() const;

    void set(const char* name, int v);
    void set(const char* name, float v);
    void set(const char* name, const glm::vec2& v);
    void set(const char* name, const glm::vec3& v);
    void set(const char* name, const glm::vec4& v);
    void set(const char* name, const glm::mat4& v);

private:
    GLint location(const char* name);
    GLuint program_ = 0;
    std::unordered_map<std::string, GLint> locations_;
};

std::string readTextFile(const std::string& path);  // throws std::runtime_error

}  // namespace explorer
