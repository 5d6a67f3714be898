import { isBuiltin } from './builtins.js';

/**
 * Names a body, a param or a shape input may not take. GLSL ES 3.00 §3.8 lists the keywords and the words
 * reserved for future use (a compiler rejects them as identifiers); §3.7 reserves `gl_` and `__`; sdfgraph
 * reserves `sg_` for the names it generates, so user text can never clash with them.
 */
const RESERVED = new Set(
  (
    'attribute const uniform varying layout centroid flat smooth noperspective patch sample break continue do for while ' +
    'switch case default if else subroutine in out inout float double int void bool true false invariant discard return ' +
    'mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4 vec2 vec3 vec4 ivec2 ivec3 ivec4 ' +
    'bvec2 bvec3 bvec4 uint uvec2 uvec3 uvec4 lowp mediump highp precision sampler2D sampler3D samplerCube ' +
    'sampler2DShadow samplerCubeShadow sampler2DArray sampler2DArrayShadow isampler2D isampler3D isamplerCube ' +
    'isampler2DArray usampler2D usampler3D usamplerCube usampler2DArray struct coherent volatile restrict readonly ' +
    'writeonly resource atomic_uint common partition active asm class union enum typedef template this goto inline ' +
    'noinline public static extern external interface long short half fixed unsigned superp input output hvec2 hvec3 ' +
    'hvec4 dvec2 dvec3 dvec4 fvec2 fvec3 fvec4 sampler3DRect filter image1D image2D image3D imageCube iimage1D ' +
    'iimage2D iimage3D iimageCube uimage1D uimage2D uimage3D uimageCube image1DArray image2DArray iimage1DArray ' +
    'iimage2DArray uimage1DArray uimage2DArray imageBuffer iimageBuffer uimageBuffer sampler1D sampler1DShadow ' +
    'sampler1DArray sampler1DArrayShadow isampler1D isampler1DArray usampler1D usampler1DArray sampler2DRect ' +
    'sampler2DRectShadow isampler2DRect usampler2DRect samplerBuffer isamplerBuffer usamplerBuffer sampler2DMS ' +
    'isampler2DMS usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray sizeof cast namespace using main'
  ).split(' '),
);

/** GLSL ES 3.00 built-in functions outside the subset (§8.6-8.9 and the rest of §8.3): texture lookups and the like. */
const OTHER_BUILTINS = new Set(
  (
    'texture textureProj textureLod textureOffset texelFetch texelFetchOffset textureProjOffset textureLodOffset ' +
    'textureProjLod textureProjLodOffset textureGrad textureGradOffset textureProjGrad textureProjGradOffset ' +
    'textureSize dFdx dFdy fwidth isnan isinf floatBitsToInt floatBitsToUint intBitsToFloat uintBitsToFloat ' +
    'packSnorm2x16 unpackSnorm2x16 packUnorm2x16 unpackUnorm2x16 packHalf2x16 unpackHalf2x16 outerProduct ' +
    'lessThan lessThanEqual greaterThan greaterThanEqual equal notEqual any all not modf packed'
  ).split(' '),
);

/** GLSL ES 3.00 built-ins that ES 1.00 lacks (ES 3.00 §8 against ES 1.00 §8); the scene also compiles for WebGL 1. */
const ES3_ONLY = new Set(
  'sinh cosh tanh asinh acosh atanh trunc round roundEven determinant transpose inverse'.split(' '),
);

/** True for built-ins that only GLSL ES 3.00 has. */
export const isEs3Only = (name: string): boolean => ES3_ONLY.has(name);

/** True for the texture functions (§8.8), which a distance function must not call. */
export const isTextureFunction = (name: string): boolean => /^(texture|texel)/.test(name);

/** True for built-in functions of GLSL ES 3.00 that the subset leaves out. */
export const isOtherBuiltin = (name: string): boolean => OTHER_BUILTINS.has(name);

/** Why `name` cannot name a variable, param or shape input, or null when it can. */
export function nameProblem(name: string): string | null {
  if (!/^[A-Za-z_][A-Za-z0-9_]*$/.test(name))
    return `"${name}" is not a GLSL name (letters, digits and _, not starting with a digit)`;
  if (name.startsWith('sg_')) return `Names starting with sg_ are reserved for sdfgraph: rename "${name}"`;
  if (name.startsWith('gl_')) return `Names starting with gl_ are reserved by GLSL: rename "${name}"`;
  if (name.includes('__')) return `Names containing __ are reserved by GLSL: rename "${name}"`;
  if (RESERVED.has(name)) return `"${name}" is a GLSL keyword: choose another name`;
  if (isBuiltin(name) || OTHER_BUILTINS.has(name) || ES3_ONLY.has(name))
    return `"${name}" is a GLSL built-in function: choose another name`;
  return null;
}
