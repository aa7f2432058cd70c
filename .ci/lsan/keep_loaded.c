/* Preloaded into the ASan run of the Vulkan paths (.ci/run step 3): dlclose() does nothing, so the
 * Vulkan loader cannot unmap the driver (lavapipe, LLVM) and the validation layer at vkDestroyInstance.
 * LeakSanitizer runs at exit; with those libraries unmapped it cannot scan their globals (so memory
 * they still hold looks leaked) nor name them in a stack (so no suppression can match). Kept loaded,
 * what they hold is not reported, and what they really leak is matched by name in vulkan.supp, while
 * leaking code of our own is still reported. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
