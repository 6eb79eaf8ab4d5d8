// facet: a fast CPU renderer for triangle meshes. Include this for all of the public API.
#pragma once

#include <facet/camera.hpp>
#include <facet/error.hpp>
#include <facet/io.hpp>
#include <facet/light.hpp>
#include <facet/material.hpp>
#include <facet/mesh.hpp>
#include <facet/names.hpp>
#include <facet/render.hpp>
#include <facet/scene.hpp>
#include <facet/texture.hpp>
#include <facet/version.hpp>
