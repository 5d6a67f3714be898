// Renderer uniforms (paper 3.2: camera and scene options are passed down from the CPU as uniforms).
// One declaration a line: `uniform TYPE NAME; // DEFAULT | what it is`. DEFAULT is the value the
// shadertoy target bakes in (and the renderer's option default); `@EXPR` makes it a shadertoy expression.
// A uniform that a renderer option sets says only `option NAME`: that option's entry in
// packages/renderer/src/options.ts (its options table, which the editor's controls show) documents it.
// Options that choose code (render mode, classic march, effects on or off) are no uniforms but
// compile-time constants of the shader's variant (assemble.ts); a variant declares only the uniforms
// its code reads.
uniform vec2 sg_resolution; // @iResolution.xy | render target size in pixels
uniform float sg_frame; // 0 | progressive frame index; 0 renders pixel centres, >0 jitters sub-pixel and lens samples
uniform vec3 sg_eye; // 0, 2.5, 6 | camera position
uniform vec3 sg_target; // 0, 0.5, 0 | point the camera looks at
uniform vec3 sg_up; // 0, 1, 0 | camera up hint
uniform float sg_fov; // 45 | vertical field of view in degrees
uniform int sg_maxSteps; // 128 | option maxSteps
uniform float sg_epsilon; // 0.0005 | option epsilon
uniform float sg_maxDist; // 100 | option maxDistance
uniform float sg_smoothing; // 1 | option smoothing
uniform float sg_stepFactor; // 1 | 1 / Lipschitz bound of the scene, from packUniforms
uniform vec4 sg_slowBound; // 0, 0, 0, 1e10 | sphere around the parts that need sg_stepFactor (PackedUniforms.slowBound); full steps outside it
uniform float sg_overRelax; // 1.5 | option overRelaxation
uniform vec4 sg_sceneBound; // 0, 0, 0, 0 | scene bounding sphere, centre xyz and radius w
uniform float sg_depthRange; // 20 | option depthRange
uniform float sg_stepsRange; // 128 | option stepsRange
uniform vec3 sg_lightDir; // 0.5, 0.8, 0.33 | option lightDirection
uniform vec3 sg_lightColor; // 1, 1, 1 | option lightColor
uniform float sg_ambient; // 0.15 | option ambient
uniform float sg_diffuse; // 0.85 | option diffuse
uniform float sg_specular; // 0.4 | option specular
uniform float sg_shininess; // 32 | option shininess
// The lights (packages/renderer/src/lights.ts), two vec4 each: xyz the direction towards the light or its
// position, w 0 directional, 1 point; rgb colour times intensity, w shadow softness k (0: no shadow).
uniform vec4 sg_lights[8]; // 0.5,0.8,0.33,0, 1,1,1,16, 0,1,0,0, 0,0,0,0, 0,1,0,0, 0,0,0,0, 0,1,0,0, 0,0,0,0 | lightUniforms
uniform vec3 sg_background; // 0.1, 0.12, 0.15 | option background
uniform vec3 sg_skyHorizon; // 0.5, 0.6, 0.75 | option skyHorizon
uniform vec3 sg_skyZenith; // 0.12, 0.28, 0.62 | option skyZenith
uniform float sg_fogDensity; // 0.05 | option fogDensity
uniform vec3 sg_fogColor; // 0.1, 0.12, 0.15 | option fogColor
uniform float sg_aoStrength; // 3 | option aoStrength
uniform float sg_aoStep; // 0.1 | option aoStep
uniform float sg_sssStrength; // 0 | option sssStrength
uniform float sg_sssStep; // 0.1 | option sssStep
uniform vec3 sg_sssColor; // 1, 0.4, 0.3 | option sssColor
uniform float sg_shadowK; // 16 | option shadowSoftness
uniform int sg_shadowSteps; // 64 | option shadowSteps
uniform float sg_shadowMaxDist; // 20 | option shadowMaxDistance
uniform float sg_glowStrength; // 0 | option glowStrength
uniform float sg_glowRadius; // 0.15 | option glowRadius
uniform vec3 sg_glowColor; // 1, 0.6, 0.2 | option glowColor
uniform float sg_aperture; // 0 | option aperture
uniform float sg_focusDist; // 0 | option focusDistance
uniform float sg_gamma; // 2.2 | option gamma
