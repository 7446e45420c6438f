// The bundle is served from any path by `scx view` and needs nothing from the internet.
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  build: { chunkSizeWarningLimit: 2000 },
});
