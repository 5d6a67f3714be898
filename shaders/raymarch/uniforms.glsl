// Renderer uniforms (paper 3.2: camera and scene options are passed down from the CPU as uniforms).
// One declaration a line: `uniform TYPE NAME; // DEFAULT | what it is`. DEFAULT is the value the
// shadertoy target bakes in (and the renderer's option default); `@EXPR` makes it a shadertoy expression.
// Options that choose code (render mode, classic march, effects on or off) are no uniforms but
// compile-time constants of the shader's variant (assemble.ts); a variant declares only the uniforms
// its code reads.
uniform vec2 sg_resolution; // @iResolution.xy | render target size in pixels
uniform float sg_frame; // 0 | progressive frame index; 0 renders pixel centres, >0 jitters sub-pixel and lens samples
uniform vec3 sg_eye; // 0, 2.5, 6 | camera position
uniform vec3 sg_target; // 0, 0.5, 0 | point the camera looks at
uniform vec3 sg_up; // 0, 1, 0 | camera up hint
uniform float sg_fov; // 45 | vertical field of view in degrees
uniform int sg_maxSteps; // 128 | march step limit (the loop runs to SG_MAX_STEPS_CAP and breaks here)
uniform float sg_epsilon; // 0.0005 | hit distance of the fast march (the classic one has the paper's fixed 0.001)
uniform float sg_maxDist; // 100 | far limit of every march
uniform float sg_smoothing; // 1 | smoothing coefficient 0.1..1 times the scene's safe step factor (paper 3.3.1)
uniform float sg_stepFactor; // 1 | 1 / Lipschitz bound of the scene, from packUniforms
uniform vec4 sg_slowBound; // 0, 0, 0, 1e10 | sphere around the parts that need sg_stepFactor (PackedUniforms.slowBound); full steps outside it
uniform float sg_overRelax; // 1.5 | largest over-relaxation factor, 1 = plain sphere tracing (Keinert et al. 2014; Balint and Valasek 2018)
uniform vec4 sg_sceneBound; // 0, 0, 0, 0 | scene bounding sphere, centre xyz and radius w
uniform float sg_depthRange; // 20 | distance shown as white in depth mode
uniform float sg_stepsRange; // 128 | step count shown as the top of the heat map in steps mode
uniform vec3 sg_lightDir; // 0.5, 0.8, 0.33 | direction towards the light (normalised by the shader)
uniform vec3 sg_lightColor; // 1, 1, 1 | light intensity I_L per channel
uniform float sg_ambient; // 0.15 | ambient term k_a of equation (1)
uniform float sg_diffuse; // 0.85 | diffuse coefficient k_d of equation (1)
uniform float sg_specular; // 0.4 | specular coefficient k_s of equation (1)
uniform float sg_shininess; // 32 | specular exponent n of equation (1)
uniform vec3 sg_background; // 0.1, 0.12, 0.15 | colour of rays that miss
uniform float sg_fogDensity; // 0.05 | fog(x) = exp(-density * x), 0 disables (paper 3.5.3)
uniform vec3 sg_fogColor; // 0.1, 0.12, 0.15 | colour far pixels fade to
uniform float sg_aoStrength; // 3 | k of equation (3), 0 disables
uniform float sg_aoStep; // 0.1 | sample spacing delta of equation (3)
uniform float sg_sssStrength; // 0 | subsurface scattering strength, 0 disables (paper 3.5.5)
uniform float sg_sssStep; // 0.1 | subsurface sample spacing along the ray
uniform vec3 sg_sssColor; // 1, 0.4, 0.3 | colour of scattered light
uniform float sg_shadowK; // 16 | penumbra factor k: small is soft, large is hard
uniform int sg_shadowSteps; // 64 | shadow march step limit
uniform float sg_shadowMaxDist; // 20 | shadow ray length
uniform float sg_glowStrength; // 0 | glow from near misses of the primary ray, 0 disables
uniform float sg_glowRadius; // 0.15 | distance over which the glow fades
uniform vec3 sg_glowColor; // 1, 0.6, 0.2 | glow colour
uniform float sg_aperture; // 0 | lens radius for depth of field, 0 = pinhole
uniform float sg_focusDist; // 0 | focus distance along the view axis; 0 = the camera target
uniform float sg_gamma; // 2.2 | display gamma applied in colour mode, 1 = none
