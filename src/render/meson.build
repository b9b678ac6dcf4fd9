# render: off-screen OpenGL 3.3 (OSMesa and/or EGL surfaceless, meson options osmesa / egl),
# embedded shaders and font, beam views, plots, text (FreeType), PNG (libpng). The only
# library that links GL, EGL, OSMesa, FreeType or libpng.
osmesa_dep = dependency('osmesa', required: get_option('osmesa'))
egl_dep = dependency('egl', required: get_option('egl'))
png_dep = dependency('libpng')
freetype_dep = dependency('freetype2')
if not osmesa_dep.found() and not egl_dep.found()
  error('src/render needs an off-screen GL backend: OSMesa (libosmesa6-dev) or EGL (libegl-dev)')
endif

embed_bin = executable('embed_bin', 'embed_bin.c', native: true)
render_gen = []
foreach sh : ['geom.vert', 'geom.frag', 'text.vert', 'text.frag']
  render_gen += custom_target('shader_' + sh.underscorify(),
    input: files('../../shaders' / sh),
    output: 'shader_' + sh.underscorify() + '.c',
    command: [embed_bin, '@INPUT@', '@OUTPUT@', 'ancf_shader_' + sh.underscorify(), 'text'])
endforeach
render_gen += custom_target('font_dejavu_sans',
  input: files('../../data/fonts/DejaVuSans.ttf'),
  output: 'font_dejavu_sans.c',
  command: [embed_bin, '@INPUT@', '@OUTPUT@', 'ancf_font_dejavu_sans'])

render_src = ['gl_api.c', 'glctx.c', 'gpu.c', 'canvas.c', 'font.c', 'colormap.c', 'ticks.c',
              'legend.c', 'renderer.c', 'beam_view.c', 'plot.c', 'png_io.c']
render_args = []
render_ext = [png_dep, freetype_dep, m_dep]
if osmesa_dep.found()
  render_src += 'glctx_osmesa.c'
  render_args += '-DRD_HAVE_OSMESA'
  render_ext += osmesa_dep
endif
if egl_dep.found()
  render_src += 'glctx_egl.c'
  render_args += '-DRD_HAVE_EGL'
  render_ext += egl_dep
endif

render_lib = static_library('ancf_render', render_src, render_gen,
  c_args: render_args,
  include_directories: src_inc,
  dependencies: [fem_dep] + render_ext)
render_dep = declare_dependency(link_with: render_lib, include_directories: src_inc,
  dependencies: [fem_dep] + render_ext)
render_backends = []
if osmesa_dep.found()
  render_backends += 'osmesa'
endif
if egl_dep.found()
  render_backends += 'egl'
endif
