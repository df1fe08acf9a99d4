// perf/peers/cornell.pov: the benchmark Cornell box (data/cornell/cornell.obj + .mtl, scenes/cornell.json)
// for POV-Ray 3.7, for perf/peers. Same triangles (the OBJ's quads split as fans, as the loader does),
// same camera, same Lambertian albedos, same light; radiosity limited to one diffuse bounce.
// Output is linear radiance: render with +FH (Radiance .hdr) and File_Gamma=1.0, e.g.
//   povray +Iperf/peers/cornell.pov +O/tmp/pov.hdr +FH File_Gamma=1.0 +W600 +H400 +WT2 -D
//          Declare=ErrorBound=0.5 Declare=PretraceEnd=0.01 +A0.0 +AM1 +R3
//
// Radiometry (how the image comes out in the renderer's units, so that the RMSE against
// data/references/cornell-path.exr means something):
// - Every finish is diffuse 1, ambient 0, no highlights. POV-Ray's classic diffuse term is
//   pigment * light_colour * attenuation * cos(theta_s) (no 1/pi), and a radiosity sample is the
//   cosine-weighted mean radiance over the hemisphere, i.e. E_indirect / pi: both match a
//   Lambertian surface's L = albedo * E / pi once the light colour is scaled as below.
// - The quad light (L = (17, 12, 4) over 130 x 105 mm at y = 548.3, facing -y) is an area_light of
//   AreaN x AreaM lightlets placed at the cell centres (the axes are shortened by (n-1)/n, as POV-Ray
//   puts its outer lightlets on the axis ends), with area_illumination on so that every lightlet
//   gets its own distance, spot and cosine terms. Each lightlet is a spotlight pointing down with
//   tightness 1 and radius = falloff = 90: its intensity falls as cos(theta_l), i.e. a one-sided
//   Lambertian emitter (nothing above the light's plane is lit, like the ceiling in the reference).
//   fade_power 2 with fade_distance 1 (mm) gives 2 / (1 + d^2) ~= 2 / d^2 (relative error 1/d^2 < 3e-5
//   for every lit point, d > 200 mm). A lightlet of area dA must give L dA cos_l cos_s / (pi d^2),
//   so the colour (POV-Ray divides it among the lightlets) is L * A / (2 pi) = L * 2172.46.
// - Shadows: POV-Ray multiplies the lightlets' summed unshadowed light by the visible fraction of
//   its (adaptive) shadow-ray grid, not lightlet by lightlet: exact outside penumbrae only.
// - The emitter itself is a quad with emission (17, 12, 4) for the camera only: no_shadow and
//   no_radiosity, so it is neither an occluder nor counted a second time by radiosity gathering.
#version 3.7;

#ifndef (Radiosity)      #declare Radiosity = 1;        #end  // 0: direct light only
#ifndef (Count)          #declare Count = 512;          #end  // gather rays per sample (the cache's 512)
#ifndef (ErrorBound)     #declare ErrorBound = 0.5;     #end
#ifndef (LowErr)         #declare LowErr = 0.5;         #end  // low_error_factor
#ifndef (PretraceStart)  #declare PretraceStart = 0.08; #end
#ifndef (PretraceEnd)    #declare PretraceEnd = 0.01;   #end
#ifndef (NearestCount)   #declare NearestCount = 5;     #end
#ifndef (MinReuse)       #declare MinReuse = 0.015;     #end
#ifndef (AreaN)          #declare AreaN = 9;            #end  // lightlets along x (130 mm)
#ifndef (AreaM)          #declare AreaM = 7;            #end  // lightlets along z (105 mm)
#ifndef (Adaptive)       #declare Adaptive = 1;         #end

global_settings {
  assumed_gamma 1.0
  max_trace_level 5
  #if (Radiosity)
  radiosity {
    count Count
    recursion_limit 1            // one diffuse bounce, the transport of the reference
    error_bound ErrorBound
    low_error_factor LowErr
    pretrace_start PretraceStart
    pretrace_end PretraceEnd
    nearest_count NearestCount
    minimum_reuse MinReuse
    gray_threshold 0
    brightness 1
    adc_bailout 0.001
    normal off
    media off
    always_sample off
  }
  #end
}

#default { finish { ambient 0 diffuse 1 specular 0 phong 0 emission 0 } }

camera {
  perspective
  location <278, 273, -800>
  // Vertical fov 39.3 degrees: |direction| = 0.5 / tan(19.65 deg) with |up| = 1. right is -x,
  // as in the renderer's right-handed frame (the red x = 556 wall is on the left).
  direction <0, 0, 1.4002950565651087>
  up <0, 1, 0>
  right <-1.5, 0, 0>
}

#declare L_Light = <17, 12, 4>;
#declare A_Light = 130 * 105;
#ifndef (Lightlets)      #declare Lightlets = 0;        #end  // 1: AreaN x AreaM separate spotlights
#if (Lightlets)
// Each lightlet its own light source: its own shadow ray, so visibility is exact lightlet by
// lightlet (an area_light shares one visible fraction among all its lightlets).
#declare I = 0;
#while (I < AreaN)
  #declare J = 0;
  #while (J < AreaM)
    #declare P = <213 + 130 * (I + 0.5) / AreaN, 548.3, 227 + 105 * (J + 0.5) / AreaM>;
    light_source {
      P
      color rgb L_Light * A_Light / (2 * pi) / (AreaN * AreaM)
      spotlight point_at P - y tightness 1 radius 90 falloff 90
      fade_distance 1 fade_power 2
    }
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
#else
light_source {
  <278, 548.3, 279.5>
  color rgb L_Light * A_Light / (2 * pi)
  spotlight
  point_at <278, 0, 279.5>
  tightness 1
  radius 90
  falloff 90
  fade_distance 1
  fade_power 2
  area_light <130 * (AreaN - 1) / AreaN, 0, 0>, <0, 0, 105 * (AreaM - 1) / AreaM>, AreaN, AreaM
  adaptive Adaptive
  area_illumination on
}

#end

// The emitter as the camera sees it.
polygon {
  5, <213, 548.3, 227>, <343, 548.3, 227>, <343, 548.3, 332>, <213, 548.3, 332>, <213, 548.3, 227>
  pigment { rgb L_Light }
  finish { ambient 0 diffuse 0 emission 1 }
  no_shadow
  no_radiosity
}

#declare T_White = texture { pigment { rgb <0.73, 0.73, 0.73> } };
#declare T_Green = texture { pigment { rgb <0.14, 0.45, 0.091> } };
#declare T_Red   = texture { pigment { rgb <0.63, 0.065, 0.05> } };

// Geometry: data/cornell/cornell.obj, vertex for vertex.
mesh {  // white: 26 triangles
  triangle { <552.8, 0, 0>, <0, 0, 0>, <0, 0, 559.2> }
  triangle { <552.8, 0, 0>, <0, 0, 559.2>, <549.6, 0, 559.2> }
  triangle { <556, 548.8, 0>, <556, 548.8, 559.2>, <0, 548.8, 559.2> }
  triangle { <556, 548.8, 0>, <0, 548.8, 559.2>, <0, 548.8, 0> }
  triangle { <549.6, 0, 559.2>, <0, 0, 559.2>, <0, 548.8, 559.2> }
  triangle { <549.6, 0, 559.2>, <0, 548.8, 559.2>, <556, 548.8, 559.2> }
  triangle { <130, 165, 65>, <82, 165, 225>, <240, 165, 272> }
  triangle { <130, 165, 65>, <240, 165, 272>, <290, 165, 114> }
  triangle { <290, 0, 114>, <290, 165, 114>, <240, 165, 272> }
  triangle { <290, 0, 114>, <240, 165, 272>, <240, 0, 272> }
  triangle { <130, 0, 65>, <130, 165, 65>, <290, 165, 114> }
  triangle { <130, 0, 65>, <290, 165, 114>, <290, 0, 114> }
  triangle { <82, 0, 225>, <82, 165, 225>, <130, 165, 65> }
  triangle { <82, 0, 225>, <130, 165, 65>, <130, 0, 65> }
  triangle { <240, 0, 272>, <240, 165, 272>, <82, 165, 225> }
  triangle { <240, 0, 272>, <82, 165, 225>, <82, 0, 225> }
  triangle { <423, 330, 247>, <265, 330, 296>, <314, 330, 456> }
  triangle { <423, 330, 247>, <314, 330, 456>, <472, 330, 406> }
  triangle { <423, 0, 247>, <423, 330, 247>, <472, 330, 406> }
  triangle { <423, 0, 247>, <472, 330, 406>, <472, 0, 406> }
  triangle { <472, 0, 406>, <472, 330, 406>, <314, 330, 456> }
  triangle { <472, 0, 406>, <314, 330, 456>, <314, 0, 456> }
  triangle { <314, 0, 456>, <314, 330, 456>, <265, 330, 296> }
  triangle { <314, 0, 456>, <265, 330, 296>, <265, 0, 296> }
  triangle { <265, 0, 296>, <265, 330, 296>, <423, 330, 247> }
  triangle { <265, 0, 296>, <423, 330, 247>, <423, 0, 247> }
  texture { T_White }
}
mesh {  // green: 2 triangles
  triangle { <0, 0, 559.2>, <0, 0, 0>, <0, 548.8, 0> }
  triangle { <0, 0, 559.2>, <0, 548.8, 0>, <0, 548.8, 559.2> }
  texture { T_Green }
}
mesh {  // red: 2 triangles
  triangle { <552.8, 0, 0>, <549.6, 0, 559.2>, <556, 548.8, 559.2> }
  triangle { <552.8, 0, 0>, <556, 548.8, 559.2>, <556, 548.8, 0> }
  texture { T_Red }
}
