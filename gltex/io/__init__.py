"""File input and output at the project's boundaries: one module per format (COLMAP models in
`gltex.io.colmap`, EXIF GPS in `gltex.io.exif`, ...), each converting to gltex's conventions."""
