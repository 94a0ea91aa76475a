"""The stages of the paper's pipeline, one module each, shared by both engines.

========================  =====================================================
paper stage               module
========================  =====================================================
§II-B  D_E                :mod:`.distance` (dense voxel field, exact block band)
§II-C  B_inner            :mod:`.inside` (ray parity, Side_of_triangle_mesh)
Eq. 2  D(k)               :mod:`.offset` (and Steiner's first guess of k)
§II-D  Eq. 3, I_in/I_out  :mod:`.constraints`
§II-F  the mouth          :mod:`.mouth` (chimney, shell guard, enclosed voids)
§II-E  isosurface         :mod:`.isosurface` (marching cubes, Mesh_3, projection)
§II-F  connect            :mod:`.connect` (manifold3d boolean, CGAL corefinement)
§II-G  cheap V(k)         :mod:`.surrogate` (the CGAL engine's cell fractions)
§II-G  solve V(k) = V_t   :mod:`vesselcgal.solver`
========================  =====================================================

Stages use the primitives below them (:mod:`vesselcgal.grid`,
:mod:`vesselcgal.blocks`, :mod:`vesselcgal.surface`, :mod:`vesselcgal.topology`,
:mod:`vesselcgal.volume`, :mod:`vesselcgal.inputs`) and never an engine.
"""
